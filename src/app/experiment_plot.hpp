#pragma once
/// @file experiment_plot.hpp
/// The experiments' plots, drawn by tools/plot_experiment.py (matplotlib)
/// from their CSVs, which stay the source of truth.

#include <ostream>
#include <string>
#include <vector>

namespace myofem::app {

/// Runs the plotting script on `csv_paths` (the first is the main curve) and
/// says so on `log`; nothing when `plot_path` is empty. Throws InputError
/// naming the plot when the script fails.
/// @param[in] kind "tension-length" or "quick-release"
void plot_experiment(const std::string& kind, const std::vector<std::string>& csv_paths, const std::string& plot_path,
                     std::ostream& log);

}  // namespace myofem::app
