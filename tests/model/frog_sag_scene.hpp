#pragma once
/// @file frog_sag_scene.hpp
/// The reduced-model tests' scene: scenes/frog_sag.toml without its surfaces
/// and camera, in a temporary file named after the running test.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace myofem::testing_support {

/// Also removes a basis an earlier run of the same name kept beside it
/// ([reduction] basis_cache): no test reads what another run left.
inline std::string write_scene(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  std::filesystem::path kept(path);
  std::filesystem::remove(kept.replace_extension(".basis"));
  return path;
}

/// @param material [material] model ("linear", "neo_hookean", ...)
/// @param simulation lines of [simulation]
/// @param reduction tables after it ([reduction], colliders), or empty
inline std::string frog_sag(const std::string& material, const std::string& simulation, const std::string& reduction) {
  return R"([mesh]
generator = "box"
size = [1.0, 1.0, 6.0]
divisions = [1, 1, 4]
origin = [-0.5, -0.5, 0.0]
[material]
model = ")" + material + R"("
youngs_modulus = 1000.0
poisson_ratio = 0.49
density = 1.04
[gravity]
acceleration = [0.0, -980.0, 0.0]
[damping]
mass = 2.0
stiffness = 3e-4
[muscle]
max_isometric_force = 2.77e5
max_shortening_velocity = 1.0
force_velocity = true
activation = [[0.0, 0.0], [1.5, 0.0], [1.55, 1.0]]
[[tendon]]
name = "bone"
nset = "ZMIN_CORNERS"
direction = [0.0, 0.0, -1.0]
rest_length = 0.5
[[tendon]]
name = "clamp"
nset = "ZMAX_CORNERS"
direction = [0.0, 0.0, 1.0]
rest_length = 0.5
measure = true
[simulation]
)" + simulation + "\n" + reduction;
}

}  // namespace myofem::testing_support
