#pragma once
/// @file penalty_law.hpp
/// The contact force magnitude as a function of the signed distance d, with
/// s = margin - d the depth into the smoothing layer and r = s / margin:
///   p = 0                              for s <= 0 (farther than margin)
///   p = k margin (r^3 - r^4 / 2)       for 0 < r < 1: the stiffness dp/ds
///                                      rises as a smoothstep k (3 r^2 - 2 r^3)
///   p = k (s - margin / 2)             for s >= margin (d <= 0: linear in penetration)
/// p, dp/dd and d2p/dd2 are continuous (a C2 force), so Newton's method and
/// CVODE see a smooth right-hand side and tangent. Under a normal load F the
/// equilibrium penetration is max(0, F / k - margin / 2) < F / k (when
/// F > k margin / 2; else the point rests inside the layer, not penetrating).
/// With margin = 0 it is the plain linear penalty k max(0, -d).

namespace myofem::contact {

struct PenaltyLaw {
  double stiffness = 0.0;  ///< k, dyne/cm per cm of penetration
  double margin = 0.0;     ///< cm, >= 0

  struct Value {
    double force = 0.0;  ///< p >= 0, dyne, along the outward normal
    double slope = 0.0;  ///< dp/dd <= 0, dyne/cm
  };
  Value operator()(double distance) const;

  /// The energy P(d) whose derivative is -p (dP/dd = -force), zero beyond
  /// the margin: k margin^2 (r^4/4 - r^5/10) in the layer, then
  /// P(margin) + k ((s^2 - margin^2)/2 - margin (s - margin)/2) for s >= margin;
  /// erg (dyne cm).
  double energy(double distance) const;

  /// -slope / k in [0, 1]: how far into the contact a point is (0 beyond the
  /// margin, 1 at and under the surface); weights the contact damping.
  double engagement(double distance) const;
};

}  // namespace myofem::contact
