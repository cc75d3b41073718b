// [reduction]: the reduced model's basis, and the solvers it allows.

#include <filesystem>
#include <limits>
#include <string>

#include "scene/table_readers.hpp"
#include "util/errors.hpp"

namespace myofem::scene {

ReductionSettings read_reduction(TableReader& table, IntegratorOptions::LinearSolver linear_solver) {
  ReductionSettings settings;
  settings.file = table.file();
  settings.line = table.line_of("");
  // the reduced state is small and dense: CVODE's dense solver (or its difference quotients)
  using Solver = IntegratorOptions::LinearSolver;
  if (linear_solver != Solver::reduced && linear_solver != Solver::dense)
    throw InputError(table.file(), settings.line,
                     "[reduction]: [simulation] linear_solver = \"" + std::string(choice_name(linear_solver)) +
                         "\" does not apply: a reduced model uses CVODE's dense solver on its 2r state");
  if (table.has("modes") && table.has("cutoff_hz"))
    table.fail("cutoff_hz", "give either modes or cutoff_hz, not both");
  if (table.has("modes")) {
    const long modes = table.integer("modes", 0);
    if (modes < 1) table.fail("modes", "must be a whole number >= 1");
    // more than the model's free DOFs is refused with their count once the model is built
    if (modes > std::numeric_limits<int>::max()) table.fail("modes", "is more than any model's free DOFs");
    settings.modes = static_cast<int>(modes);
  }
  if (table.has("cutoff_hz")) settings.cutoff_hz = table.positive_number("cutoff_hz");
  settings.corrections = table.boolean("corrections", settings.corrections);
  settings.damp_fast_modes = table.boolean("damp_fast_modes", settings.damp_fast_modes);
  const long derivatives = table.integer("modal_derivatives", settings.modal_derivatives);
  if (derivatives < 0 || derivatives > 40) table.fail("modal_derivatives", "must be a whole number from 0 to 40");
  settings.modal_derivatives = static_cast<int>(derivatives);
  if (table.has("cubature_tolerance")) {
    const double tolerance = table.positive_number("cubature_tolerance");
    if (!(tolerance < 1.0)) table.fail("cubature_tolerance", "must be a number between 0 and 1 (a relative error)");
    settings.cubature_tolerance = tolerance;
  }
  if (table.has("training_duration")) settings.training_duration = table.positive_number("training_duration");
  for (const char* key : {"training_rtol", "training_tolerance", "training_snapshots"})
    if (table.has(key) && !settings.training_duration) table.fail(key, "needs training_duration");
  if (table.has("training_rtol")) {
    const double rtol = table.positive_number("training_rtol");
    if (!(rtol < 1.0)) table.fail("training_rtol", "must be a number between 0 and 1 (a relative tolerance)");
    settings.training_rtol = rtol;
  }
  if (table.has("training_tolerance")) {
    const double tolerance = table.positive_number("training_tolerance");
    if (!(tolerance < 1.0)) table.fail("training_tolerance", "must be a number between 0 and 1 (a relative singular value)");
    settings.training_tolerance = tolerance;
  }
  if (table.has("training_snapshots")) {
    const long snapshots = table.integer("training_snapshots", 0);
    if (snapshots < 1 || snapshots > 10000) table.fail("training_snapshots", "must be a whole number from 1 to 10000");
    settings.training_snapshots = static_cast<int>(snapshots);
  }
  // kept beside the scene, as the cage is: `basis_cache = "F"` (relative to the scene) names it, false keeps none
  namespace fs = std::filesystem;
  const fs::path scene(table.file());
  if (table.is_boolean("basis_cache") && !table.boolean("basis_cache", true)) {
    settings.basis_cache.clear();
  } else if (table.has("basis_cache") && !table.is_boolean("basis_cache")) {
    const std::string name = table.string("basis_cache", "");
    if (name.empty()) table.fail("basis_cache", "must name a file, or be false (keep no basis)");
    const fs::path path(name);
    settings.basis_cache = (path.is_absolute() ? path : scene.parent_path() / path).string();
  } else {
    table.boolean("basis_cache", true);  // true: the default place
    settings.basis_cache = (scene.parent_path() / (scene.stem().string() + ".basis")).string();
  }
  return settings;
}

}  // namespace myofem::scene
