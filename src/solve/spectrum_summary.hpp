#pragma once
/// @file spectrum_summary.hpp
/// The damped spectrum by decade of |lambda|: how many eigenvalues lie in
/// each decade and how damped they are. An implicit integrator must resolve
/// the lightly damped ones that a load change excites (they ring), so this is
/// what to look at when choosing tolerances and step limits.

#include <Eigen/Core>

#include <ostream>
#include <vector>

namespace myofem::solve {

/// Light damping: such a mode rings for more than about 1/(2 pi 0.2) ~ 1 period.
inline constexpr double lightly_damped_ratio = 0.2;

struct SpectrumDecade {
  double low = 0.0, high = 0.0;  ///< |lambda| in [low, high), rad/s
  int count = 0;                 ///< eigenvalues (one per conjugate pair)
  int lightly_damped = 0;        ///< of them with zeta < lightly_damped_ratio
  double min_damping_ratio = 0.0, max_damping_ratio = 0.0;
};

/// Decades of |lambda| from the eigenvalues (Im >= 0, one per conjugate pair,
/// rad/s); zeta = -Re lambda / |lambda|. Eigenvalues with |lambda| <= 1e-10
/// of the largest (rigid-body motions, zero up to roundoff) fall in no decade.
std::vector<SpectrumDecade> spectrum_by_decade(const Eigen::VectorXcd& eigenvalues);

/// Eigenvalues with |lambda| below `omega` rad/s and zeta < lightly_damped_ratio.
int lightly_damped_below(const Eigen::VectorXcd& eigenvalues, double omega);

/// The decades as a short table (one line each), prefixed by "# ".
void print_spectrum(const Eigen::VectorXcd& eigenvalues, std::ostream& out);

}  // namespace myofem::solve
