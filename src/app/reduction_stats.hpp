#pragma once
/// @file reduction_stats.hpp
/// `--stats` with [reduction]: the basis, its build and the cost per step,
/// two lines after CVODE's counters (nothing for the full model).

#include <ostream>

#include "model/dynamics.hpp"
#include "solve/cvode_integrator.hpp"

namespace myofem::app {

void write_reduction_stats(const model::Dynamics& dynamics, const solve::IntegratorStats& stats, std::ostream& log);

}  // namespace myofem::app
