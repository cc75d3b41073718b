// The reduced basis' key (model/basis_key.hpp): whatever decides the basis
// changes it (the mesh, the material, a [reduction] key, the cubature's
// tolerance, the activation and the tendons' anchors at t = 0, the cutoff's
// default from the frame rate where it is used, the training run's window),
// and what does not leaves it (the duration, the integrator's tolerances, the
// output interval, the camera and the look, the activation after t = 0).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frog_sag_scene.hpp"
#include "model/basis_key.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

/// The frog sag scene (1 x 1 x 4 bricks) with `edits` (from, to) applied, and `more` after it.
std::string frog(const std::vector<std::pair<std::string, std::string>>& edits, const std::string& more = "",
                 const std::string& reduction = "[reduction]\nmodes = 6\nmodal_derivatives = 2\n") {
  std::string text = testing_support::frog_sag("linear", "duration = 2.0\nrtol = 1e-3", reduction + more);
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

std::uint64_t key_of(const std::string& text) {
  static int count = 0;
  return model::basis_key(scene::load_scene(testing_support::write_scene(std::to_string(++count) + ".toml", text)));
}

}  // namespace

TEST(BasisKey, ChangesWithWhatDecidesTheBasis) {
  const std::uint64_t base = key_of(frog({}));
  EXPECT_EQ(key_of(frog({})), base);  // deterministic
  const std::vector<std::pair<std::string, std::string>> changes = {
      {"divisions = [1, 1, 4]", "divisions = [1, 1, 5]"},                       // the mesh
      {"youngs_modulus = 1000.0", "youngs_modulus = 1100.0"},                   // the material
      {"model = \"linear\"", "model = \"corotational\""},
      {"density = 1.04", "density = 1.05"},
      {"acceleration = [0.0, -980.0, 0.0]", "acceleration = [0.0, -981.0, 0.0]"},  // gravity
      {"stiffness = 3e-4", "stiffness = 4e-4"},                                 // damping
      {"max_isometric_force = 2.77e5", "max_isometric_force = 2.5e5"},          // the fibers
      {"activation = [[0.0, 0.0],", "activation = [[0.0, 0.1],"},               // activation at t = 0
      {"rest_length = 0.5", "rest_length = 0.6"},                               // a tendon
      {"modes = 6", "modes = 7"},                                               // [reduction] keys
      {"modal_derivatives = 2", "modal_derivatives = 3"},
      {"[simulation]\n", "[simulation]\nmass_matrix = \"lumped\"\n"},           // the mass matrix
  };
  for (const auto& change : changes) EXPECT_NE(key_of(frog({change})), base) << change.first << " -> " << change.second;
  EXPECT_NE(key_of(frog({}, "cubature_tolerance = 0.01\n")), base);
  EXPECT_NE(key_of(frog({}, "cubature_tolerance = 0.01\n")), key_of(frog({}, "cubature_tolerance = 0.02\n")));
  EXPECT_NE(key_of(frog({}, "corrections = false\n")), base);
  // a tendon's anchor moved at t = 0, and not only later
  EXPECT_NE(key_of(frog({{"measure = true", "measure = true\nmotion = [[0.0, 0.0, 0.0, 0.1], [1.0, 0.0, 0.0, 0.2]]"}})),
            key_of(frog({{"measure = true", "measure = true\nmotion = [[0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.2]]"}})));
}

TEST(BasisKey, StaysWithWhatDoesNotDecideTheBasis) {
  const std::uint64_t base = key_of(frog({}));
  const std::vector<std::vector<std::pair<std::string, std::string>>> same = {
      {{"duration = 2.0", "duration = 3.0"}},
      {{"rtol = 1e-3", "rtol = 1e-5\natol = 1e-7\nmax_order = 3"}},
      {{"[simulation]\n", "[simulation]\noutput_interval = 0.02\n"}},
      {{"activation = [[0.0, 0.0], [1.5, 0.0], [1.55, 1.0]]", "activation = [[0.0, 0.0], [0.5, 0.0], [0.6, 0.7]]"}},
      {{"activation = [[0.0, 0.0], [1.5, 0.0], [1.55, 1.0]]", "activation = [[0.0, 0.0], [1.0, 0.0], [1.01, 1.0]]\n"
                                                              "activation_dynamics = true"}},
      {{"measure = true", "measure = true\nmotion = [[0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.2]]"}},
  };
  for (const auto& edits : same) EXPECT_EQ(key_of(frog(edits)), base) << edits.front().second;
  // the camera, lights and frames' look; the frame rate where `modes` is given
  EXPECT_EQ(key_of(frog({}, "[camera]\neye = [10.0, 0.0, 3.0]\n[render]\nfps = 24.0\nwidth = 320\nheight = 240\n")), base);
  // where the basis is kept is not what it is
  EXPECT_EQ(key_of(frog({}, "basis_cache = \"elsewhere.basis\"\n")), base);
}

TEST(BasisKey, TheCutoffsDefaultEntersByItsValue) {
  const std::string by_cutoff = "[reduction]\nmodal_derivatives = 2\n";
  const std::uint64_t at_30 = key_of(frog({}, "[render]\nfps = 30.0\n", by_cutoff));
  EXPECT_NE(key_of(frog({}, "[render]\nfps = 24.0\n", by_cutoff)), at_30);  // cutoff 48 Hz, not 60
  EXPECT_EQ(key_of(frog({}, "cutoff_hz = 60.0\n[render]\nfps = 24.0\n", by_cutoff)), at_30);  // 60 Hz either way
  // with `modes` the cutoff serves only damp_fast_modes
  const std::string damped = "[reduction]\nmodes = 6\nmodal_derivatives = 2\ndamp_fast_modes = true\n";
  EXPECT_NE(key_of(frog({}, "[render]\nfps = 24.0\n", damped)), key_of(frog({}, "[render]\nfps = 30.0\n", damped)));
}

TEST(BasisKey, ATrainingRunAddsTheActivationOverItsWindow) {
  const std::string training = "[reduction]\nmodes = 6\nmodal_derivatives = 2\ntraining_duration = 1.0\n";
  const std::uint64_t base = key_of(frog({}, "", training));
  EXPECT_NE(base, key_of(frog({})));
  // after the window: the same run
  EXPECT_EQ(key_of(frog({{"[1.55, 1.0]", "[1.6, 1.0]"}}, "", training)), base);
  // within it: another
  EXPECT_NE(key_of(frog({{"[1.5, 0.0], [1.55, 1.0]", "[0.5, 0.0], [0.55, 1.0]"}}, "", training)), base);
  EXPECT_NE(key_of(frog({}, "training_rtol = 1e-4\n", training)), base);
  // with activation dynamics the clip's duration too (the dynamics' grid spans it)
  const std::string dynamics = "activation = [[0.0, 0.0], [1.5, 0.0], [1.55, 1.0]]\nactivation_dynamics = true";
  const std::string activation = "activation = [[0.0, 0.0], [1.5, 0.0], [1.55, 1.0]]";
  EXPECT_NE(key_of(frog({{activation, dynamics}, {"duration = 2.0", "duration = 3.0"}}, "", training)),
            key_of(frog({{activation, dynamics}}, "", training)));
}
