#pragma once
/// @file experiment_output.hpp
/// The paper's experiments as CSV (the source of truth for their plots) and,
/// for tension-length, the table it logs:
///
///     tension-length: length_norm, fiber_length_passive_norm,
///                     fiber_length_active_norm, passive_force_dyn,
///                     total_force_dyn, active_force_dyn
///     quick-release:  time_s, force_dyn, length_norm

#include <ostream>
#include <vector>

#include "io/csv_table.hpp"
#include "model/quick_release.hpp"
#include "model/tension_length.hpp"

namespace myofem::io {

CsvTable tension_length_table(const std::vector<model::TensionLengthPoint>& points);

/// Fixed-width columns for a terminal: lengths to 4 decimals, forces to 5 significant digits.
void write_tension_length_log(const std::vector<model::TensionLengthPoint>& points, std::ostream& log);

CsvTable quick_release_table(const std::vector<model::QuickReleaseSample>& samples);

}  // namespace myofem::io
