#pragma once
/// @file modes_output.hpp
/// `myofem modes`' listing and CSV: one row per mode,
///
///     mode frequency_hz [natural_hz damped_hz damping_ratio] [muscle muscle_share]
///
/// (muscle and muscle_share for a scene of several muscles: see
/// model::ModelModes::mode_muscle)
/// (`nan` where no damped eigenvalue pairs with the mode), after `# ` lines
/// saying what was linearised; with the spectrum, the damped eigenvalues by
/// decade after the rows.

#include <ostream>

#include "io/csv_table.hpp"
#include "model/model_modes.hpp"

namespace myofem::io {

/// The rows, with the damped columns when `damped`.
/// @param[in] separator ',' for the CSV, ' ' for the listing
CsvTable modes_table(const model::ModelModes& modes, bool damped, char separator);

/// The listing: `# ` notes (what was linearised, why at rest, K's asymmetry,
/// the damped columns' meaning), the rows, and with `spectrum` the damped
/// spectrum. The plain listing keeps the contract's `mode frequency_hz`
/// rows alone on `out` and its notes go to `notes`; with `damped` or
/// `spectrum` everything goes to `out`.
void write_modes_listing(const model::ModelModes& modes, bool damped, bool spectrum, std::ostream& out,
                         std::ostream& notes);

}  // namespace myofem::io
