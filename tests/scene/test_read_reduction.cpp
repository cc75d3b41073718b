// [reduction]: the reduced model's basis, read into its settings; the keys'
// checks, and the linear solvers a reduced model allows.

#include <gtest/gtest.h>

#include "scene/table_readers.hpp"
#include "table_fixture.hpp"

namespace {

using namespace myofem;
using namespace myofem::scene;
using namespace myofem::scene::testing;
using Solver = IntegratorOptions::LinearSolver;

auto read_with(Solver solver) {
  return [solver](TableReader& table) { return read_reduction(table, solver); };
}
const auto read_default = read_with(Solver::reduced);

TEST(ReadReduction, AnEmptyTableHoldsTheDefaults) {
  const ReductionSettings r = read_whole("", "[reduction]", read_default);
  const ReductionSettings defaults;
  EXPECT_EQ(r.modes, 0);
  EXPECT_FALSE(r.cutoff_hz);
  EXPECT_DOUBLE_EQ(r.cutoff(30.0), 60.0);  // twice the fps
  EXPECT_EQ(r.corrections, defaults.corrections);
  EXPECT_EQ(r.modal_derivatives, defaults.modal_derivatives);
  EXPECT_EQ(r.damp_fast_modes, defaults.damp_fast_modes);
  EXPECT_FALSE(r.cubature_tolerance);  // the whole mesh
  EXPECT_FALSE(r.training_duration);   // no training run
  EXPECT_FALSE(r.training_rtol);
  EXPECT_FALSE(r.training_snapshots);
  EXPECT_FALSE(r.training_tolerance);
  EXPECT_EQ(r.file, "scene.toml");
}

TEST(ReadReduction, EveryKeyIntoItsSetting) {
  const ReductionSettings by_count =
      read_whole("modes = 12\ncorrections = false\nmodal_derivatives = 3\ndamp_fast_modes = true\n"
                 "cubature_tolerance = 0.02",
                 "[reduction]", read_with(Solver::dense));
  EXPECT_EQ(by_count.modes, 12);
  EXPECT_FALSE(by_count.cutoff_hz);
  EXPECT_FALSE(by_count.corrections);
  EXPECT_EQ(by_count.modal_derivatives, 3);
  EXPECT_TRUE(by_count.damp_fast_modes);
  EXPECT_EQ(by_count.cubature_tolerance, 0.02);
  const ReductionSettings trained = read_whole(
      "modes = 30\ntraining_duration = 0.2\ntraining_rtol = 1e-2\ntraining_snapshots = 40\ntraining_tolerance = 1e-5",
      "[reduction]", read_default);
  EXPECT_EQ(trained.training_duration, 0.2);
  EXPECT_EQ(trained.training_rtol, 1e-2);
  EXPECT_EQ(trained.training_snapshots, 40);
  EXPECT_EQ(trained.training_tolerance, 1e-5);
  const ReductionSettings by_cutoff = read_whole("cutoff_hz = 45.0", "[reduction]", read_default);
  EXPECT_EQ(by_cutoff.modes, 0);
  EXPECT_EQ(by_cutoff.cutoff(30.0), 45.0);
}

TEST(ReadReduction, BadValuesFailAtTheirKey) {
  EXPECT_TRUE(fails_with(failure_of("modes = 10\ncutoff_hz = 30.0", "[reduction]", read_default), 2,
                         "give either modes or cutoff_hz, not both"));
  EXPECT_TRUE(fails_with(failure_of("modes = 0", "[reduction]", read_default), 1, "[reduction] modes: must be"));
  EXPECT_TRUE(fails_with(failure_of("modes = 2.5", "[reduction]", read_default), 1, "modes"));
  // a count past any model: not "must be >= 1" (the model's own DOF count refuses one past it, test_scene)
  EXPECT_TRUE(fails_with(failure_of("modes = 100000000000", "[reduction]", read_default), 1,
                         "modes: is more than any model's free DOFs"));
  EXPECT_EQ(read_whole("modes = 1000000000", "[reduction]", read_default).modes, 1000000000);
  EXPECT_TRUE(fails_with(failure_of("cutoff_hz = -1.0", "[reduction]", read_default), 1, "cutoff_hz: must be > 0"));
  EXPECT_TRUE(fails_with(failure_of("\nmodal_derivatives = -1", "[reduction]", read_default), 2,
                         "modal_derivatives: must be a whole number from 0 to 40"));
  EXPECT_TRUE(fails_with(failure_of("modal_derivatives = 41", "[reduction]", read_default), 1, "from 0 to 40"));
  EXPECT_TRUE(fails_with(failure_of("corrections = 1", "[reduction]", read_default), 1, "corrections"));
  EXPECT_TRUE(fails_with(failure_of("cubature_tolerance = 0.0", "[reduction]", read_default), 1,
                         "cubature_tolerance: must be > 0"));
  EXPECT_TRUE(fails_with(failure_of("modes = 5\ncubature_tolerance = 1.5", "[reduction]", read_default), 2,
                         "cubature_tolerance: must be a number between 0 and 1"));
  EXPECT_TRUE(fails_with(failure_of("training_duration = 0.0", "[reduction]", read_default), 1,
                         "training_duration: must be > 0"));
  EXPECT_TRUE(fails_with(failure_of("modes = 5\ntraining_rtol = 1e-2", "[reduction]", read_default), 2,
                         "training_rtol: needs training_duration"));
  EXPECT_TRUE(fails_with(failure_of("training_duration = 0.1\ntraining_rtol = 2.0", "[reduction]", read_default), 2,
                         "training_rtol: must be a number between 0 and 1"));
  EXPECT_TRUE(fails_with(failure_of("training_duration = 0.1\ntraining_tolerance = 1.0", "[reduction]", read_default),
                         2, "training_tolerance: must be a number between 0 and 1"));
  EXPECT_TRUE(fails_with(failure_of("training_duration = 0.1\ntraining_snapshots = 0", "[reduction]", read_default),
                         2, "training_snapshots: must be a whole number from 1 to 10000"));
  EXPECT_TRUE(fails_with(failure_of("mode = 10", "[reduction]", read_default), 1, "mode"));  // unknown key
}

// the reduced state is small and dense: a sparse solver does not apply
TEST(ReadReduction, TakesTheReducedOrDenseSolverOnly) {
  EXPECT_NO_THROW(read_whole("modes = 5", "[reduction]", read_with(Solver::reduced)));
  EXPECT_NO_THROW(read_whole("modes = 5", "[reduction]", read_with(Solver::dense)));
  for (const Solver solver : {Solver::klu, Solver::reduced_embedded})
    EXPECT_TRUE(fails_with(failure_of("modes = 5", "[reduction]", read_with(solver)), 1,
                           "linear_solver = \"" + std::string(choice_name(solver)) + "\" does not apply"));
}

}  // namespace

// where the basis is kept across runs: beside the scene by default, a file relative to it, or nowhere
TEST(ReadReduction, TheBasisIsKeptBesideTheSceneOrWhereBasisCacheSays) {
  EXPECT_EQ(read_whole("modes = 5", "[reduction]", read_default).basis_cache, "scene.basis");
  EXPECT_EQ(read_whole("modes = 5\nbasis_cache = true", "[reduction]", read_default).basis_cache, "scene.basis");
  EXPECT_EQ(read_whole("modes = 5\nbasis_cache = false", "[reduction]", read_default).basis_cache, "");
  EXPECT_EQ(read_whole("modes = 5\nbasis_cache = \"kept/frog.basis\"", "[reduction]", read_default).basis_cache,
            "kept/frog.basis");
  EXPECT_EQ(read_whole("modes = 5\nbasis_cache = \"/var/tmp/frog.basis\"", "[reduction]", read_default).basis_cache,
            "/var/tmp/frog.basis");
  EXPECT_TRUE(fails_with(failure_of("modes = 5\nbasis_cache = \"\"", "[reduction]", read_default), 2,
                         "basis_cache: must name a file, or be false"));
  EXPECT_TRUE(fails_with(failure_of("modes = 5\nbasis_cache = 3", "[reduction]", read_default), 2, "basis_cache"));
}
