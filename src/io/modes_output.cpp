#include "io/modes_output.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "solve/spectrum_summary.hpp"
#include "util/number_format.hpp"

namespace myofem::io {

namespace {

std::string hz_or_nan(double omega) { return std::isfinite(omega) ? format_number(omega / (2.0 * M_PI)) : "nan"; }

}  // namespace

CsvTable modes_table(const model::ModelModes& result, bool damped, char separator) {
  std::vector<std::string> columns = {"mode", "frequency_hz"};
  if (damped) columns.insert(columns.end(), {"natural_hz", "damped_hz", "damping_ratio"});
  const bool muscles = !result.mode_muscle.empty();
  if (muscles) columns.insert(columns.end(), {"muscle", "muscle_share"});
  CsvTable table(std::move(columns), separator);
  const Eigen::VectorXd hz = result.modes.undamped_hz();
  for (int i = 0; i < hz.size(); ++i) {
    table.cell(i + 1).cell(hz[i]);
    if (damped) {
      const solve::DampedMode& d = result.modes.damped[static_cast<std::size_t>(i)];
      table.text(hz_or_nan(d.natural_omega)).text(hz_or_nan(d.damped_omega));
      if (std::isnan(d.damping_ratio))
        table.text("nan");
      else
        table.cell(d.damping_ratio);
    }
    if (muscles) table.text(result.mode_muscle[static_cast<std::size_t>(i)]).cell(result.mode_muscle_share[static_cast<std::size_t>(i)]);
    table.end_row();
  }
  return table;
}

void write_modes_listing(const model::ModelModes& result, bool damped, bool spectrum, std::ostream& out,
                         std::ostream& notes_stream) {
  damped = damped || spectrum;
  std::ostream& notes = damped ? out : notes_stream;
  notes << "# modes of " << result.linearised << "; " << result.num_dofs << " free DOFs\n";
  if (!result.at_rest_because.empty())
    notes << "# no static equilibrium (" << result.at_rest_because
          << "): linearised about the rest state instead\n";
  if (result.num_rigid > 0) {
    const int num_rigid = result.num_rigid, num_zero = result.num_zero;
    const int listed = std::min(num_rigid, static_cast<int>(result.modes.undamped_omega2.size()));
    notes << "# " << num_rigid << " rigid-body mode" << (num_rigid > 1 ? "s" : "") << ": " << result.free_motions
          << "; ";
    if (num_zero > 0)
      notes << "mode" << (num_zero > 1 ? "s 1-" + std::to_string(num_zero) : std::string(" 1")) << " at frequency 0";
    if (num_zero < listed) notes << (num_zero > 0 ? ", " : "") << listed - num_zero << " resisted by the linearisation (tension)";
    notes << "\n";
  }
  if (result.modes.stiffness_asymmetry > 1e-12)
    notes << "# K = -df/du is not symmetric (|K - K^T|/|K| = " << format_number(result.modes.stiffness_asymmetry)
          << "): frequency_hz is of its symmetric part; the damped columns use K itself\n";
  if (damped)
    out << "# frequency_hz: K phi = w^2 M phi; natural_hz |lambda|/2pi, damped_hz Im(lambda)/2pi and damping_ratio "
           "-Re(lambda)/|lambda| of (lambda^2 M + lambda D + K) phi = 0 (overdamped: the real pair's); nan: unpaired\n";
  if (!result.mode_muscle.empty())
    notes << "# muscle: the one holding the largest share of the mode's kinetic energy phi^T M phi; muscle_share: that "
             "share of the whole\n";
  modes_table(result, damped, ' ').write(out);
  if (spectrum) solve::print_spectrum(result.modes.eigenvalues, out);
}

}  // namespace myofem::io
