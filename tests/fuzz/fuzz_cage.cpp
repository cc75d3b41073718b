// libFuzzer: caging (cage::run_cage_job, what `myofem cage` does): a
// surface loaded through assimp (the first byte picks its format, as in
// fuzz_surface) and caged in 2 x 2 x 4 bricks. A cage must be a valid mesh
// (indices in range, finite nodes, no inverted element) holding every
// vertex or warning of those it does not; a surface that cannot be caged is an InputError (it encloses no
// volume) or a SolverError (no valid cage: exit 1 with the cause).

#include <cstdint>
#include <string>

#include "cage/cage_job.hpp"
#include "fuzz_input.hpp"

using namespace myofem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const extensions[] = {"obj", "stl", "ply", "off", "gltf", "glb"};
  if (size < 1) return 0;
  const std::string name = std::string("muscle.") + extensions[data[0] % 6];
  const std::string path = fuzz::write_input(name, data + 1, size - 1);
  fuzz::expect_result_or_input_error([&] {
    cage::CageJob job;
    job.surface = path;
    job.options.bricks = Eigen::Vector3i(2, 2, 4);
    try {
      const cage::CagedMuscle caged = cage::run_cage_job(job);
      const fem::Mesh& mesh = caged.cage.mesh;
      fuzz::require(mesh.num_elements() == 16, "2 x 2 x 4 bricks");
      fuzz::require(mesh.nodes.allFinite(), "finite nodes");
      fuzz::require(mesh.elements.minCoeff() >= 0 && mesh.elements.maxCoeff() < mesh.num_nodes(),
                    "element corners in range");
      fuzz::require(caged.cage.min_jacobian > 0.0, "no inverted element");
      // a vertex the pushes could not take in is the builder's documented
      // fallback (the embedding extrapolates it), never silent
      fuzz::require(caged.cage.num_outside == 0 || !caged.cage.warnings.empty(), "a vertex outside is warned of");
    } catch (const SolverError&) {
      // no valid cage: `myofem cage` exits 1 naming the cause
    }
  });
  return 0;
}
