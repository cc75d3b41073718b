#include "solve/spectrum_summary.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "util/number_format.hpp"

namespace myofem::solve {

namespace {

/// |lambda| at or below this fraction of the largest is a zero (rigid-body)
/// eigenvalue up to the companion matrix's roundoff.
constexpr double rigid_fraction = 1e-10;

double damping_ratio(std::complex<double> lambda) { return -lambda.real() / std::abs(lambda); }

}  // namespace

std::vector<SpectrumDecade> spectrum_by_decade(const Eigen::VectorXcd& eigenvalues) {
  std::vector<SpectrumDecade> decades;
  if (eigenvalues.size() == 0) return decades;
  const double largest = eigenvalues.cwiseAbs().maxCoeff();
  for (const std::complex<double>& lambda : eigenvalues) {
    const double magnitude = std::abs(lambda);
    if (!(magnitude > rigid_fraction * largest)) continue;
    const double low = std::pow(10.0, std::floor(std::log10(magnitude)));
    auto decade = std::find_if(decades.begin(), decades.end(), [&](const SpectrumDecade& d) { return d.low == low; });
    const double zeta = damping_ratio(lambda);
    if (decade == decades.end()) {
      decades.push_back({low, 10.0 * low, 0, 0, zeta, zeta});
      decade = decades.end() - 1;
    }
    ++decade->count;
    decade->lightly_damped += zeta < lightly_damped_ratio;
    decade->min_damping_ratio = std::min(decade->min_damping_ratio, zeta);
    decade->max_damping_ratio = std::max(decade->max_damping_ratio, zeta);
  }
  std::sort(decades.begin(), decades.end(), [](const auto& a, const auto& b) { return a.low < b.low; });
  return decades;
}

int lightly_damped_below(const Eigen::VectorXcd& eigenvalues, double omega) {
  int count = 0;
  for (const std::complex<double>& lambda : eigenvalues)
    count += std::abs(lambda) < omega && std::abs(lambda) > 0.0 && damping_ratio(lambda) < lightly_damped_ratio;
  return count;
}

void print_spectrum(const Eigen::VectorXcd& eigenvalues, std::ostream& out) {
  out << "# spectrum of the damped problem (one eigenvalue per conjugate pair; zeta = -Re(lambda)/|lambda|)\n"
      << "# |lambda|_rad_per_s  count  zeta<" << lightly_damped_ratio << "  zeta_min  zeta_max\n";
  for (const SpectrumDecade& d : spectrum_by_decade(eigenvalues)) {
    // # %8.3g-%-8.3g %6d %8d %9.4g %9.4g
    out << "# " << align_right(format_number(d.low, 3), 8) << '-' << align_left(format_number(d.high, 3), 8) << ' '
        << align_right(std::to_string(d.count), 6) << ' ' << align_right(std::to_string(d.lightly_damped), 8) << ' '
        << align_right(format_number(d.min_damping_ratio, 4), 9) << ' '
        << align_right(format_number(d.max_damping_ratio, 4), 9) << '\n';
  }
  const double largest = eigenvalues.size() ? eigenvalues.cwiseAbs().maxCoeff() : 0.0;
  const auto rigid = std::count_if(eigenvalues.begin(), eigenvalues.end(),
                                   [&](const std::complex<double>& l) { return !(std::abs(l) > rigid_fraction * largest); });
  if (rigid > 0) out << "# " << rigid << " eigenvalues of |lambda| <= " << rigid_fraction << " |lambda|_max (rigid-body motions) left out\n";
  out << "# lightly damped (zeta < " << lightly_damped_ratio << ") below 1000 rad/s (159 Hz): "
      << lightly_damped_below(eigenvalues, 1000.0) << "\n";
}

}  // namespace myofem::solve
