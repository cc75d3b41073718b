#include "contact/blended_penalty.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace myofem::contact {

BlendedPenalty blended_penalty(const PenaltyLaw& law, double blend, const std::vector<PenaltyCandidate>& candidates,
                               bool with_hessian) {
  if (candidates.empty()) throw std::invalid_argument("blended_penalty: no candidates");
  const int size = static_cast<int>(candidates.front().gradient.size());
  const int count = static_cast<int>(candidates.size());
  const double inverse_blend2 = 1.0 / (blend * blend);

  // the weights, shifted by the largest exponent (the closest) for range
  std::vector<double> weight(count), energy(count), slope(count), curvature(count), exponent_slope(count);
  double top = -INFINITY;
  for (const auto& c : candidates) top = std::max(top, -c.distance * c.distance * inverse_blend2);
  double total = 0.0;
  for (int t = 0; t < count; ++t) {
    const double d = candidates[t].distance;
    weight[t] = std::exp(-d * d * inverse_blend2 - top);
    total += weight[t];
    const PenaltyLaw::Value v = law(d);
    energy[t] = law.energy(d);
    slope[t] = -v.force;       // P' = -p
    curvature[t] = -v.slope;   // P'' = -dp/dd
    exponent_slope[t] = -2.0 * d * inverse_blend2;
  }
  BlendedPenalty out;
  for (int t = 0; t < count; ++t) {
    weight[t] /= total;
    out.energy += weight[t] * energy[t];
  }
  out.gradient = Eigen::VectorXd::Zero(size);
  out.normal = Eigen::VectorXd::Zero(size);
  Eigen::VectorXd exponent_mean = Eigen::VectorXd::Zero(size);  // abar
  std::vector<double> c(count);
  for (int t = 0; t < count; ++t) {
    c[t] = slope[t] + (energy[t] - out.energy) * exponent_slope[t];
    out.gradient += weight[t] * c[t] * candidates[t].gradient;
    out.normal += weight[t] * candidates[t].gradient;
    exponent_mean += weight[t] * exponent_slope[t] * candidates[t].gradient;
  }
  if (!with_hessian) return out;

  out.hessian = -out.gradient * exponent_mean.transpose();
  out.hessian -= exponent_mean * out.gradient.transpose();
  const double exponent_curvature = -2.0 * inverse_blend2;
  for (int t = 0; t < count; ++t) {
    const double a1 = exponent_slope[t];
    const double b = curvature[t] + 2.0 * a1 * slope[t] + (energy[t] - out.energy) * (exponent_curvature + a1 * a1);
    out.hessian.noalias() += (weight[t] * b) * candidates[t].gradient * candidates[t].gradient.transpose();
    out.hessian.noalias() += (weight[t] * c[t]) * candidates[t].hessian;
  }
  return out;
}

}  // namespace myofem::contact
