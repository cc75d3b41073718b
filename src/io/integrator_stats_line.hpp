#pragma once
/// @file integrator_stats_line.hpp
/// `--stats`: CVODE's counters as one line of text, the same for every
/// command that integrates (simulate, render, quick-release), so that a
/// script reads them one way (tools/work_precision.py, tests/app/test_stress):
///
///     cvode: steps 6709, rhs evaluations 9873, linear setups 1201, factorizations 1201,
///     jacobian evaluations 96, newton iterations 9871, convergence failures 3,
///     error test failures 412[, stability order reductions 2]
///
/// (one line; the order reductions only when stability limit detection cut an order).

#include <ostream>
#include <string>

#include "solve/cvode_integrator.hpp"

namespace myofem::io {

/// The line, without its line break.
std::string integrator_stats_line(const solve::IntegratorStats& stats);

/// The line and a line break, to `out`.
void write_integrator_stats(const solve::IntegratorStats& stats, std::ostream& out);

}  // namespace myofem::io
