#include "contact/penalty_law.hpp"

namespace myofem::contact {

PenaltyLaw::Value PenaltyLaw::operator()(double distance) const {
  const double s = margin - distance;
  if (s <= 0.0) return {};
  if (s >= margin) return {stiffness * (s - 0.5 * margin), -stiffness};
  const double r = s / margin;  // 0 .. 1 across the layer
  // dp/ds = k (3 r^2 - 2 r^3): the smoothstep from 0 to k
  return {stiffness * margin * (r * r * r - 0.5 * r * r * r * r), -stiffness * r * r * (3.0 - 2.0 * r)};
}

double PenaltyLaw::energy(double distance) const {
  const double s = margin - distance;
  if (s <= 0.0) return 0.0;
  if (s >= margin) {
    const double layer = stiffness * margin * margin * (0.25 - 0.1);
    return layer + stiffness * (0.5 * (s * s - margin * margin) - 0.5 * margin * (s - margin));
  }
  const double r = s / margin;
  return stiffness * margin * margin * (0.25 * r * r * r * r - 0.1 * r * r * r * r * r);
}

double PenaltyLaw::engagement(double distance) const {
  const double s = margin - distance;
  if (s <= 0.0) return 0.0;
  if (s >= margin) return 1.0;
  const double r = s / margin;
  return r * r * (3.0 - 2.0 * r);
}

}  // namespace myofem::contact
