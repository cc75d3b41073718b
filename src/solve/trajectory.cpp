#include "solve/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "util/profiler.hpp"
#include "util/progress.hpp"

namespace myofem::solve {

std::vector<double> output_times(double duration, double interval) {
  // a fixed grid, so the same scene gives the same rows
  const long num_outputs = static_cast<long>(std::floor(duration / interval * (1.0 + 1e-12)));
  std::vector<double> times;
  for (long k = 1; k <= num_outputs; ++k) times.push_back(std::min(k * interval, duration));
  if (times.empty() || times.back() < duration * (1.0 - 1e-12)) times.push_back(duration);
  return times;
}

IntegratorStats integrate_trajectory(const SecondOrderSystem& system, const std::vector<double>& kinks,
                                     const IntegratorOptions& options, double duration, double interval,
                                     const OutputCallback& output, double until) {
  MYOFEM_PROFILE_SCOPE("solve.integrate");
  const int n = system.size();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
  CvodeIntegrator integrator(system, options);
  integrator.initialize(0.0, u, v);
  output(0.0, u, v);

  const std::vector<double> times = output_times(duration, interval);

  auto next_kink = kinks.begin();
  integrator.set_stop_time(next_kink != kinks.end() ? *next_kink : duration);
  for (double t : times) {
    if (t > until * (1.0 + 1e-12)) break;
    // restart at every kink before t
    while (next_kink != kinks.end() && *next_kink < t) {
      integrator.solution_at(*next_kink, u, v);
      integrator.reinitialize(*next_kink, u, v);
      ++next_kink;
      integrator.set_stop_time(next_kink != kinks.end() ? *next_kink : duration);
    }
    integrator.solution_at(t, u, v);
    output(t, u, v);
    if (progress::active()) {
      progress::set_steps(integrator.stats().steps);
      progress::report(t);
    }
  }
  record_in_profile(integrator.stats());
  return integrator.stats();
}

}  // namespace myofem::solve
