// libFuzzer: surface loading (embed::load_surface, through assimp) and its
// embedding in a mesh (embed::SurfaceEmbedding), as render does with a
// [[surface]]. The first byte picks the file's format by its extension. A
// loaded surface must have triangles with vertices in range and finite
// positions; its embedding, vertices inside the mesh (or an InputError).
// (`myofem cage` is not on main yet: caging is not fuzzed.)

#include <cstdint>
#include <string>

#include "embed/surface_embedding.hpp"
#include "embed/surface_mesh.hpp"
#include "fem/box_mesh.hpp"
#include "fuzz_input.hpp"

using namespace myofem;

namespace {

// Embedding a vertex outside the mesh searches for its nearest element
// point by point: about 1.5 ms each under ASan, so a shipped surface lying
// wholly outside a small block took the fuzzer's whole second (0.1 s in a
// Release build). The block spans the shipped surfaces, and larger surfaces
// are loaded but not embedded.
constexpr int max_embedded_vertices = 200;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const extensions[] = {"obj", "stl", "ply", "off", "gltf", "glb"};
  if (size < 1) return 0;
  const std::string name = std::string("surface.") + extensions[data[0] % 6];
  const std::string path = fuzz::write_input(name, data + 1, size - 1);
  static const fem::Mesh box = fem::generate_box({120.0, 120.0, 120.0}, {2, 2, 2}, {-60.0, -60.0, -60.0});
  fuzz::expect_result_or_input_error([&] {
    const embed::TriangleMesh surface = embed::load_surface(path);
    fuzz::require(surface.num_triangles() > 0, "a surface has triangles");
    fuzz::require(surface.vertices.allFinite(), "finite vertices");
    fuzz::require(surface.triangles.minCoeff() >= 0 && surface.triangles.maxCoeff() < surface.num_vertices(),
                  "triangle corners in range");
    if (surface.num_vertices() > max_embedded_vertices) return;
    const auto embedding = embed::SurfaceEmbedding::embed(box, surface, 0.05, name);
    (void)embedding;
  });
  return 0;
}
