// The trajectory fingerprint, computed through each settings struct's one list
// of fields: every struct's list names all its fields; the fingerprint of a
// scene is what layout 3 (the hand-written version before the lists) gave, so
// caches written before still match; and every field that decides the
// trajectory changes it, while labels and the look of the frames do not.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "scene/scene.hpp"
#include "scene/scene_fingerprint.hpp"

using namespace myofem;

namespace {

std::string write_scene(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/fingerprint_" + std::to_string(::getpid()) + "_" + name + ".toml";
  std::ofstream(path) << text;
  return path;
}

const char* plain_scene = R"([mesh]
generator = "box"
size = [1.0, 2.0, 6.0]
divisions = [1, 2, 4]
[material]
youngs_modulus = 1000.0
poisson_ratio = 0.49
density = 1.04
)";

/// Every table that decides a trajectory, every key of it set off its default.
const char* rich_scene = R"([mesh]
generator = "box"
size = [1.0, 2.0, 6.0]
divisions = [1, 2, 4]
[material]
model = "corotational"
youngs_modulus = 1000.0
poisson_ratio = 0.45
density = 1.04
[gravity]
acceleration = [0.0, -980.0, 0.0]
[[fixed]]
nset = "ZMIN"
[[nodal_load]]
nset = "ZMAX"
force = [0.0, 0.0, -10]
[damping]
mass = 0.5
stiffness = 0.01
[muscle]
max_isometric_force = 2.77e5
fiber_direction = [0.1, 0.0, 1.0]
fiber_length = 5.5
fiber_force_split = "paper"
max_shortening_velocity = 5.0
pennation_deg = 10.0
force_velocity = false
activation = [[0.0, 0.0], [0.5, 1.0]]
activation_dynamics = true
activation_time = 0.02
deactivation_time = 0.05
[[tendon]]
name = "clamp"
nset = "ZMAX"
direction = [0.0, 0.0, 1.0]
rest_length = 0.5
max_force = 1e5
motion = [[0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.1]]
measure = true
[joint]
name = "arm"
coupling = "dynamic"
hinge = [0.0, 0.0, -1.0]
axis = [1.0, 0.0, 0.0]
insertion = [0.0, 0.5, -1.5]
nset = "ZMIN"
rest_angle_deg = 5.0
initial_angle_deg = 10.0
limits_deg = [-20.0, 120.0]
mass = 100.0
hand = [0.0, 3.0, -1.0]
center_of_mass = [0.0, 1.0, -1.0]
inertia = 500.0
hand_mass = 10.0
damping = 3.0
limit_stiffness = 1e9
tendon_rest_length = 0.7
tendon_max_force = 2e5
applied_force = [0.0, 0.0, 100.0]
[[collider]]
name = "ball"
shape = "sphere"
center = [0.0, -2.0, 3.0]
radius = 1.0
stiffness = 1e5
margin = 0.1
damping = 2.0
[simulation]
duration = 0.5
output_interval = 0.02
rtol = 1e-5
atol = 1e-7
max_step = 0.01
max_num_steps = 5000
linear_solver = "klu"
mass_matrix = "lumped"
atol_velocity = 1e-5
newton_matrix = "exact"
max_steps_between_setups = 3
max_steps_between_jacobians = 7
max_gamma_change = 0.2
max_order = 2
stability_limit_detection = true
[render]
fps = 24.0
)";

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::uint64_t fingerprint_of(const std::string& name, const std::string& text) {
  return scene::trajectory_fingerprint(scene::load_scene(write_scene(name, text)));
}

// The fingerprints of layout 3, hand-written over the settings before each
// struct listed its fields: computed by myofem at 03b376f on these scenes.
// A scene without tendons keeps its fingerprint; one with tendons (or a
// dynamic joint's) does not: a tendon's damping became its own (#19,
// Kelvin-Voigt instead of the tissue's beta), so its caches hold another
// trajectory.
TEST(TrajectoryFingerprint, IsLayoutThreesSoThatOldCachesStillMatch) {
  struct Case {
    const char* name;
    std::string text;
    std::uint64_t layout3;
    bool has_tendons = true;
  };
  const std::vector<Case> cases = {
      {"plain", plain_scene, 0x1c3aeea0f542e09bULL, false},
      {"rich", rich_scene, 0x1f512c0c9af0523eULL},
      {"kinematic", with(with(with(rich_scene, "coupling = \"dynamic\"", "coupling = \"kinematic\""),
                              "fiber_direction = [0.1, 0.0, 1.0]", "fiber_direction = \"eta\""),
                         "fiber_force_split = \"paper\"", "fiber_force_split = \"cross_section\""),
       0xe6cd210995a20001ULL},
      {"adams", with(with(with(rich_scene, "linear_solver = \"klu\"", "method = \"adams\"\nlinear_solver = \"dense\""),
                          "max_order = 2", "max_order = 9"),
                     "stability_limit_detection = true\n", ""),
       0x14327ef596e653b0ULL},
      {"neo_hookean", with(with(rich_scene, "\"corotational\"", "\"neo_hookean\""), "linear_solver = \"klu\"",
                           "linear_solver = \"reduced_embedded\""),
       0xcc6062b55761091aULL},
  };
  for (const auto& c : cases) {
    const std::uint64_t value = fingerprint_of(c.name, c.text);
    if (c.has_tendons)
      EXPECT_NE(value, c.layout3) << c.name;
    else
      EXPECT_EQ(value, c.layout3) << c.name;
  }
}

// a tendon's slack decides when it pulls; in the fingerprint only where set,
// as the fingerprint of layout 3 left it out
TEST(TrajectoryFingerprint, ATendonsSlackChangesIt) {
  const std::string taut = with(rich_scene, "measure = true\n", "measure = true\nslack = 0.0\n");
  const auto rich = fingerprint_of("rich", rich_scene);
  EXPECT_EQ(fingerprint_of("taut", taut), rich);  // the rich scene's, as before
  const auto slack = fingerprint_of("slack", with(rich_scene, "measure = true\n", "measure = true\nslack = 0.1\n"));
  const auto stretched = fingerprint_of("stretched", with(rich_scene, "measure = true\n", "measure = true\nslack = -0.1\n"));
  EXPECT_NE(slack, rich);
  EXPECT_NE(stretched, slack);
}

// [reduction] enters only where present, so that a full model's caches keep
// matching; then each of its settings changes it
TEST(TrajectoryFingerprint, AReductionChangesIt) {
  const std::string simulation = "[simulation]\nduration = 0.5\n";
  const std::string full = std::string(plain_scene) + simulation;
  EXPECT_EQ(fingerprint_of("full", full), fingerprint_of("full_again", full));
  const auto reduced = [&](const std::string& name, const std::string& keys) {
    return fingerprint_of(name, full + "[reduction]\n" + keys);
  };
  const auto defaults = reduced("reduction", "");
  EXPECT_NE(defaults, fingerprint_of("full", full));
  EXPECT_NE(reduced("modes", "modes = 10\n"), defaults);
  EXPECT_NE(reduced("modes", "modes = 10\n"), reduced("modes_20", "modes = 20\n"));
  EXPECT_NE(reduced("cutoff", "cutoff_hz = 30.0\n"), defaults);
  EXPECT_NE(reduced("no_corrections", "corrections = false\n"), defaults);
  EXPECT_NE(reduced("derivatives", "modal_derivatives = 2\n"), defaults);
  EXPECT_NE(reduced("damped", "damp_fast_modes = true\n"), defaults);
  EXPECT_NE(reduced("cubature", "cubature_tolerance = 0.01\n"), defaults);
  EXPECT_NE(reduced("cubature", "cubature_tolerance = 0.01\n"), reduced("cubature_coarse", "cubature_tolerance = 0.05\n"));
  const auto trained = reduced("training", "training_duration = 0.05\n");
  EXPECT_NE(trained, defaults);
  EXPECT_NE(trained, reduced("training_longer", "training_duration = 0.1\n"));
  EXPECT_NE(trained, reduced("training_rtol", "training_duration = 0.05\ntraining_rtol = 1e-2\n"));
  EXPECT_NE(trained, reduced("training_snapshots", "training_duration = 0.05\ntraining_snapshots = 20\n"));
  EXPECT_NE(trained, reduced("training_tolerance", "training_duration = 0.05\ntraining_tolerance = 1e-3\n"));
}

/// Counts the fields a list names, checks each list against its struct.
struct CompleteLists {
  std::set<std::string> checked;
  template <class T>
  void check(const T& settings, std::size_t expected) {
    std::size_t count = 0;
    std::set<std::string> names;
    visit_fields(settings, [&](const char* name, const auto&, FieldRole) {
      ++count;
      names.insert(name);
    });
    EXPECT_EQ(count, expected) << typeid(T).name() << ": a field is missing from its visit_fields";
    EXPECT_EQ(names.size(), count) << typeid(T).name() << ": a name is listed twice";
  }
};

TEST(SettingsFields, EveryStructsListNamesEveryField) {
  CompleteLists lists;
  lists.check(scene::FixedSet{}, field_count<scene::FixedSet>());
  lists.check(scene::NodalLoad{}, field_count<scene::NodalLoad>());
  lists.check(scene::RayleighDamping{}, field_count<scene::RayleighDamping>());
  // the integrator's fields in place of its member
  lists.check(scene::SimulationSettings{},
              field_count<scene::SimulationSettings>() - 1 + field_count<IntegratorOptions>());
  lists.check(scene::MuscleSpec{}, field_count<scene::MuscleSpec>());
  lists.check(scene::TendonSpec{}, field_count<scene::TendonSpec>());
  lists.check(scene::QuickReleaseSpec{}, field_count<scene::QuickReleaseSpec>());
  lists.check(scene::SurfaceSpec{}, field_count<scene::SurfaceSpec>());
  lists.check(scene::JointSpec{}, field_count<scene::JointSpec>());
  lists.check(scene::ColliderSpec{}, field_count<scene::ColliderSpec>());
  lists.check(scene::CameraSpec{}, field_count<scene::CameraSpec>());
  lists.check(scene::LightSpec{}, field_count<scene::LightSpec>());
  lists.check(scene::RenderSpec{}, field_count<scene::RenderSpec>());
  lists.check(scene::ReductionSettings{}, field_count<scene::ReductionSettings>());
  lists.check(scene::Scene{}, field_count<scene::Scene>());
}

TEST(SettingsFields, ASceneWithoutSimulationHasTheIntegratorsDefaults) {
  const scene::Scene s = scene::load_scene(write_scene("defaults", plain_scene));
  std::vector<std::uint64_t> loaded, built;
  const auto collect = [](std::vector<std::uint64_t>& into) {
    return [&into](const char*, const auto& field, FieldRole) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &field, sizeof field);
        into.push_back(bits);
      }
    };
  };
  visit_fields(s.simulation.integrator, collect(loaded));
  const IntegratorOptions built_options;
  visit_fields(built_options, collect(built));
  EXPECT_EQ(loaded, built);
}

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};
struct NoVisit {
  template <class T>
  void operator()(const char*, const T&, FieldRole) const {}
};
template <class T, class = void>
struct has_fields : std::false_type {};
template <class T>
struct has_fields<T, std::void_t<decltype(visit_fields(std::declval<T&>(), NoVisit{}))>> : std::true_type {};

/// Calls f(name, leaf, role) on every number, flag, choice and 3-vector of
/// a settings value (the first item of a list, an optional when present),
/// with the role that holds there: a presentation or derived struct's
/// fields are all that.
template <class F>
struct Leaves {
  F& f;
  FieldRole inherited = FieldRole::trajectory;

  template <class T>
  void operator()(const char* name, T& field, FieldRole role) const {
    const bool passes = inherited == FieldRole::presentation || inherited == FieldRole::derived;
    leaf(name, field, passes ? inherited : role);
  }
  template <class T>
  void leaf(const char* name, T& field, FieldRole role) const {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_same_v<T, Eigen::Vector3d>) {
      f(name, field, role);
    } else if constexpr (is_optional<T>::value) {
      if (field) leaf(name, *field, role);
    } else if constexpr (is_vector<T>::value) {
      if (!field.empty()) leaf(name, field.front(), role);
    } else if constexpr (has_fields<T>::value) {
      visit_fields(field, Leaves<F>{f, role});
    }
  }
};

template <class T>
void perturb(T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    value = !value;
  } else if constexpr (std::is_enum_v<T>) {
    const auto choices = choices_of(value);
    std::size_t i = 0;
    while (choices.entries[i].first != value) ++i;
    value = choices.entries[(i + 1) % choices.entries.size()].first;
  } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
    value.x() += 1.0;
  } else {
    value += 1;
  }
}

// each field that decides the trajectory changes the fingerprint; the rest
// (labels, lines, the look, the experiment's protocol) leave it alone
TEST(TrajectoryFingerprint, EveryTrajectoryFieldChangesItAndNoOtherDoes) {
  scene::Scene rich = scene::load_scene(write_scene("perturbed", rich_scene));
  rich.quick_release = scene::QuickReleaseSpec{};
  rich.surfaces.push_back(scene::SurfaceSpec{});
  rich.lights.push_back(scene::LightSpec{});
  rich.camera.eye = Eigen::Vector3d(1.0, 2.0, 3.0);
  rich.reduction = scene::ReductionSettings{};  // every one of its fields, the optional ones set
  rich.reduction->cutoff_hz = 40.0;
  rich.reduction->cubature_tolerance = 0.01;
  rich.reduction->training_duration = 0.05;
  rich.reduction->training_rtol = 1e-2;
  rich.reduction->training_snapshots = 20;
  rich.reduction->training_tolerance = 1e-3;
  const std::uint64_t reference = scene::trajectory_fingerprint(rich);
  int num_leaves = 0;
  {
    auto count = [&](const char*, auto&, FieldRole) { ++num_leaves; };
    visit_fields(rich, Leaves<decltype(count)>{count});
  }
  int hashed = 0, unhashed = 0;
  for (int k = 0; k < num_leaves; ++k) {
    scene::Scene copy = rich;
    int index = 0;
    std::string name;
    FieldRole role = FieldRole::trajectory;
    auto change = [&](const char* leaf_name, auto& leaf, FieldRole leaf_role) {
      if (index++ != k) return;
      perturb(leaf);
      name = leaf_name;
      role = leaf_role;
    };
    visit_fields(copy, Leaves<decltype(change)>{change});
    if (role == FieldRole::derived) continue;
    const bool decides = role != FieldRole::presentation;
    EXPECT_EQ(scene::trajectory_fingerprint(copy) != reference, decides) << "field " << k << " '" << name << "'";
    ++(decides ? hashed : unhashed);
  }
  std::printf("[ fields   ] %d hashed, %d not\n", hashed, unhashed);
  EXPECT_GT(hashed, 60);
  EXPECT_GT(unhashed, 25);
}

}  // namespace

// a tendon's damping (its own since #19) changes how it pulls in motion
TEST(TrajectoryFingerprint, ATendonsDampingRatioChangesIt) {
  const auto rich = fingerprint_of("rich", rich_scene);
  EXPECT_NE(fingerprint_of("tendon_zeta", with(rich_scene, "measure = true\n", "measure = true\ndamping_ratio = 0.5\n")),
            rich);
  EXPECT_NE(fingerprint_of("joint_zeta", with(rich_scene, "tendon_max_force = 2e5\n",
                                               "tendon_max_force = 2e5\ntendon_damping_ratio = 0.5\n")),
            rich);
}
