#include "io/experiment_output.hpp"

#include "util/number_format.hpp"

namespace myofem::io {

CsvTable tension_length_table(const std::vector<model::TensionLengthPoint>& points) {
  CsvTable csv({"length_norm", "fiber_length_passive_norm", "fiber_length_active_norm", "passive_force_dyn",
                "total_force_dyn", "active_force_dyn"});
  for (const auto& p : points) {
    csv.cell(p.length_norm).cell(p.fiber_length_passive_norm).cell(p.fiber_length_active_norm);
    csv.cell(p.passive_force).cell(p.total_force).cell(p.active_force).end_row();
  }
  return csv;
}

void write_tension_length_log(const std::vector<model::TensionLengthPoint>& points, std::ostream& log) {
  log << "length_norm  fiber_passive  fiber_active  passive_dyn  total_dyn  active_dyn\n";
  for (const auto& p : points)
    log << align_right(format_fixed(p.length_norm, 4), 8) << ' '
        << align_right(format_fixed(p.fiber_length_passive_norm, 4), 12) << ' '
        << align_right(format_fixed(p.fiber_length_active_norm, 4), 13) << ' '
        << align_right(format_number(p.passive_force, 5), 12) << ' '
        << align_right(format_number(p.total_force, 5), 10) << ' '
        << align_right(format_number(p.active_force, 5), 11) << '\n';
}

CsvTable quick_release_table(const std::vector<model::QuickReleaseSample>& samples) {
  CsvTable csv({"time_s", "force_dyn", "length_norm"});
  for (const auto& s : samples) csv.cell(s.time).cell(s.force).cell(s.length_norm).end_row();
  return csv;
}

}  // namespace myofem::io
