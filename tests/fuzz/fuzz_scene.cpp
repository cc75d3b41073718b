// libFuzzer: the scene reader and the model it builds (scene::load_scene,
// model::build_model), no solve. The scene lies in a folder whose ../assets
// is the repository's, so the shipped scenes' meshes and surfaces resolve.
// Meshes of more than max_elements bricks are read but not assembled: the
// reader is what is fuzzed, and a large model takes longer than the second a
// run may take.

#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>

#include "fuzz_input.hpp"
#include "model/model.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

// 16: the 256 bricks of the shipped frog_sag_refined, and a fuzzed 64-brick
// mesh, took more than the second to assemble in this Debug + ASan build on
// the shared (load 12 on 2 cores) machine
constexpr long max_elements = 16;

/// scratch/scenes/, beside scratch/assets -> the repository's assets
const std::filesystem::path& scenes_dir() {
  static const std::filesystem::path dir = [] {
    const auto root = fuzz::scratch_dir();
    std::filesystem::create_directories(root / "scenes");
    std::error_code ignored;
    std::filesystem::create_directory_symlink(std::filesystem::path(MYOFEM_SOURCE_DIR) / "assets", root / "assets", ignored);
    return root / "scenes";
  }();
  return dir;
}

/// A box generator's brick count from the TOML alone (0 when there is none);
/// a cage generator's counts as too many: caging takes seconds under ASan,
/// and fuzz_cage fuzzes it.
long box_bricks(const std::string& path) {
  try {
    const toml::table root = toml::parse_file(path);
    if (root["mesh"]["generator"].value_or(std::string()) == "cage") return max_elements + 1;
    const auto* divisions = root["mesh"]["divisions"].as_array();
    if (!divisions) return 0;
    long bricks = 1;
    for (const auto& d : *divisions) {
      const auto n = d.value<std::int64_t>();
      if (!n || *n < 1 || *n > 100000) return 0;  // the reader refuses it
      bricks *= *n;
      if (bricks > 1000000) return bricks;
    }
    return bricks;
  } catch (...) {
    return 0;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  scenes_dir();
  const std::string path = fuzz::write_input("scenes/fuzz.toml", data, size);
  if (box_bricks(path) > max_elements) return 0;
  fuzz::expect_result_or_input_error([&] {
    const scene::Scene scene = scene::load_scene(path);
    fuzz::require(scene.mesh.num_elements() > 0, "a scene has a mesh");
    if (scene.mesh.num_elements() > max_elements) return;
    const model::Model model = model::build_model(scene, scene.simulation.duration);
    fuzz::require(model.body != nullptr && model.operators != nullptr, "a full model");
    fuzz::require(model.operators->external_force.allFinite(), "finite loads");
  });
  return 0;
}
