#include "app/reduction_stats.hpp"

#include "model/reduced_model.hpp"
#include "util/number_format.hpp"

namespace myofem::app {

void write_reduction_stats(const model::Dynamics& dynamics, const solve::IntegratorStats& stats, std::ostream& log) {
  const model::ReducedModel* reduced = dynamics.reduced();
  if (!reduced) return;
  const model::ReductionSummary& r = reduced->summary();
  log << "reduction: basis " << r.size << " (" << r.num_modes << " modes up to " << format_number(r.highest_mode_hz)
      << " Hz";
  if (r.num_skipped_modes > 0) log << " (" << r.num_skipped_modes << " lower ones no load excites skipped)";
  log << ", " << r.num_corrections << " static corrections";
  if (r.num_refinements > 0) log << " (" << r.num_refinements << " from the refinement at full activation)";
  log << ", " << r.num_derivatives << " modal derivatives";
  if (r.num_training > 0) log << ", " << r.num_training << " from the training run";
  if (r.num_dropped > 0) log << ", " << r.num_dropped << " dropped as already in the span";
  if (r.num_damped_modes > 0) log << "; " << r.num_damped_modes << " of its modes above the cutoff damped critically";
  log << ") of " << reduced->system().full().size() << " DOFs, linearised about " << r.linearised_about << "\n";
  if (!r.read_from.empty())
    log << "reduction: read from " << r.read_from << " in " << format_number(r.read_seconds)
        << " s (its build took " << format_number(r.total_seconds) << " s); integration "
        << format_number(dynamics.integration_seconds());
  else
    log << "reduction: built in " << format_number(r.total_seconds) << " s (equilibrium "
        << format_number(r.equilibrium_seconds) << " s, eigen-solve " << format_number(r.eigen_seconds)
        << " s, corrections " << format_number(r.corrections_seconds) << " s, derivatives "
        << format_number(r.derivatives_seconds) << " s" << (r.kept_in.empty() ? "" : ", kept in " + r.kept_in)
        << "); integration " << format_number(dynamics.integration_seconds());
  log << " s, " << stats.steps << " steps, "
      << format_number(stats.steps > 0 ? 1e6 * dynamics.integration_seconds() / static_cast<double>(stats.steps) : 0.0)
      << " us per step\n";
  if (r.cubature)
    log << "reduction: cubature of " << r.cubature_kept << " of " << r.cubature_candidates
        << " elements (and " << r.cubature_exact << " tendons exact; " << r.cubature_rows << " basis rows), fit to "
        << format_number(r.cubature_error) << " on " << r.cubature_samples << " samples in "
        << format_number(r.cubature_seconds) << " s" << (r.read_from.empty() ? "" : " when it was built") << "\n";
  if (r.training_steps > 0)
    log << "reduction: training run of the full model in " << r.training_steps << " steps, with its POD "
        << format_number(r.training_seconds) << " s\n";
}

}  // namespace myofem::app
