#include "model/muscle_trajectory.hpp"

#include <algorithm>

namespace myofem::model {

std::vector<double> loading_kinks(const MuscleSystem& system, double duration) {
  std::vector<double> kinks = system.activation().kinks();
  for (const auto& group : system.tendons().groups()) {
    for (const auto* curve : {&group.motion.dx, &group.motion.dy, &group.motion.dz})
      kinks.insert(kinks.end(), curve->times().begin(), curve->times().end());
    // the payout's acceleration jumps where it starts and ends
    if (group.payout.amount != 0.0) {
      kinks.push_back(group.payout.start);
      kinks.push_back(group.payout.start + group.payout.duration);
    }
  }
  std::sort(kinks.begin(), kinks.end());
  kinks.erase(std::unique(kinks.begin(), kinks.end()), kinks.end());
  kinks.erase(std::remove_if(kinks.begin(), kinks.end(), [&](double t) { return t <= 0.0 || t >= duration; }),
              kinks.end());
  return kinks;
}

solve::IntegratorStats integrate_trajectory(const MuscleSystem& system, const solve::IntegratorOptions& options,
                                            double duration, double interval, const solve::OutputCallback& output,
                                            double until) {
  return solve::integrate_trajectory(system, loading_kinks(system, duration), options, duration, interval, output,
                                     until);
}

}  // namespace myofem::model
