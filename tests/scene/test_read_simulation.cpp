// [simulation]: every key into the typed settings the integrator takes as they are.

#include <gtest/gtest.h>

#include "scene/table_readers.hpp"
#include "table_fixture.hpp"

namespace {

using namespace myofem;
using namespace myofem::scene;
using namespace myofem::scene::testing;
using Options = IntegratorOptions;

TEST(ReadSimulation, AnEmptyTableHoldsTheDefaults) {
  const SimulationSettings sim = read_whole("", "[simulation]", read_simulation);
  const SimulationSettings defaults;
  EXPECT_EQ(sim.duration, defaults.duration);
  EXPECT_EQ(sim.output_interval, defaults.output_interval);
  EXPECT_EQ(sim.mass_matrix, MassMatrix::consistent);
  EXPECT_EQ(sim.integrator.method, Options::Method::bdf);
  EXPECT_EQ(sim.integrator.linear_solver, Options::LinearSolver::reduced);
  EXPECT_EQ(sim.integrator.newton_matrix, Options::NewtonMatrix::symmetric);
  EXPECT_EQ(sim.integrator.rtol, Options{}.rtol);
  EXPECT_EQ(sim.integrator.max_num_steps, Options{}.max_num_steps);
}

TEST(ReadSimulation, EveryKeyIntoItsTypedSetting) {
  const SimulationSettings sim = read_whole(R"(duration = 2.5
output_interval = 0.02
rtol = 1e-5
atol = 1e-7
max_step = 0.01
max_num_steps = 5000
method = "bdf"
linear_solver = "klu"
mass_matrix = "lumped"
atol_velocity = 1e-5
newton_matrix = "exact"
max_steps_between_setups = 3
max_steps_between_jacobians = 7
max_gamma_change = 0.2
max_order = 2
stability_limit_detection = true
)",
                                            "[simulation]", read_simulation);
  const Options& o = sim.integrator;
  EXPECT_EQ(sim.duration, 2.5);
  EXPECT_EQ(sim.output_interval, 0.02);
  EXPECT_EQ(sim.mass_matrix, MassMatrix::lumped);
  EXPECT_EQ(o.rtol, 1e-5);
  EXPECT_EQ(o.atol, 1e-7);
  EXPECT_EQ(o.max_step, 0.01);
  EXPECT_EQ(o.max_num_steps, 5000);
  EXPECT_EQ(o.linear_solver, Options::LinearSolver::klu);
  EXPECT_EQ(o.atol_velocity, 1e-5);
  EXPECT_EQ(o.newton_matrix, Options::NewtonMatrix::exact);
  EXPECT_EQ(o.max_steps_between_setups, 3);
  EXPECT_EQ(o.max_steps_between_jacobians, 7);
  EXPECT_EQ(o.max_gamma_change, 0.2);
  EXPECT_EQ(o.max_order, 2);
  EXPECT_TRUE(o.stability_limit_detection);
  const auto solver = [](const std::string& word) {
    return read_whole("linear_solver = \"" + word + "\"", "[simulation]", read_simulation).integrator.linear_solver;
  };
  EXPECT_EQ(solver("reduced"), Options::LinearSolver::reduced);
  EXPECT_EQ(solver("reduced_embedded"), Options::LinearSolver::reduced_embedded);
  EXPECT_EQ(solver("dense"), Options::LinearSolver::dense);
  EXPECT_EQ(read_whole("method = \"adams\"\nmax_order = 12", "[simulation]", read_simulation).integrator.method,
            Options::Method::adams);
}

TEST(ReadSimulation, ChoicesListTheirWords) {
  const auto fails = [](const std::string& text, const std::string& words) {
    return fails_with(failure_of(text, "[simulation]", read_simulation), 1, words);
  };
  EXPECT_TRUE(fails("method = \"euler\"", "[simulation] method: must be \"bdf\" or \"adams\""));
  EXPECT_TRUE(fails("linear_solver = \"lu\"", "must be \"reduced\", \"reduced_embedded\", \"klu\" or \"dense\""));
  EXPECT_TRUE(fails("mass_matrix = \"diagonal\"", "must be \"consistent\" or \"lumped\""));
  EXPECT_TRUE(fails("newton_matrix = \"approximate\"", "must be \"exact\" or \"symmetric\""));
  EXPECT_TRUE(fails("method = 2", "method: must be a string"));
}

TEST(ReadSimulation, RefusesOutOfRangeValues) {
  const auto fails = [](const std::string& text, int line, const std::string& words) {
    return fails_with(failure_of(text, "[simulation]", read_simulation), line, words);
  };
  EXPECT_TRUE(fails("rtol = 2.0", 1, "rtol: must be below 1"));
  EXPECT_TRUE(fails("duration = 0.0", 1, "duration: must be > 0"));
  EXPECT_TRUE(fails("max_step = -1.0", 1, "max_step: must be >= 0"));
  EXPECT_TRUE(fails("max_num_steps = 0", 1, "max_num_steps: must be >= 1"));
  EXPECT_TRUE(fails("max_num_steps = 1.5", 1, "max_num_steps: must be an integer"));
  EXPECT_TRUE(fails("max_steps_between_setups = 0", 1, "must be >= 1"));
  EXPECT_TRUE(fails("max_gamma_change = 0.0", 1, "max_gamma_change: must be > 0"));
  EXPECT_TRUE(fails("max_order = 6", 1, "max_order: must be a whole number from 1 to 5 for bdf"));
  EXPECT_TRUE(fails("method = \"adams\"\nmax_order = 13", 2, "from 1 to 12 for adams"));
  EXPECT_TRUE(fails("method = \"adams\"\nstability_limit_detection = true", 2, "applies to method = \"bdf\" only"));
  EXPECT_TRUE(fails("rtol = 1e-6\nrelative_tolerance = 1e-6", 2, "unknown key 'relative_tolerance' in [simulation]"));
}

}  // namespace
