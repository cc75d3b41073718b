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

double PenaltyLaw::engagement(double distance) const {
  const double s = margin - distance;
  if (s <= 0.0) return 0.0;
  if (s >= margin) return 1.0;
  const double r = s / margin;
  return r * r * (3.0 - 2.0 * r);
}

}  // namespace myofem::contact
