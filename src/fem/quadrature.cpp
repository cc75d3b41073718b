#include "fem/quadrature.hpp"

#include <cmath>
#include <stdexcept>

namespace myofem::fem {

namespace {

struct Rule1d {
  std::vector<double> points;
  std::vector<double> weights;
};

Rule1d gauss_legendre(int n) {
  switch (n) {
    case 1:
      return {{0.0}, {2.0}};
    case 2: {
      const double p = 1.0 / std::sqrt(3.0);
      return {{-p, p}, {1.0, 1.0}};
    }
    case 3: {
      const double p = std::sqrt(0.6);
      return {{-p, 0.0, p}, {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0}};
    }
    case 4: {
      const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(1.2));
      const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(1.2));
      const double wa = (18.0 + std::sqrt(30.0)) / 36.0;
      const double wb = (18.0 - std::sqrt(30.0)) / 36.0;
      return {{-b, -a, a, b}, {wb, wa, wa, wb}};
    }
    default:
      throw std::invalid_argument("gauss_hex: 1 to 4 points per direction");
  }
}

}  // namespace

std::vector<IntegrationPoint> gauss_hex(int points_per_direction) {
  const Rule1d rule = gauss_legendre(points_per_direction);
  std::vector<IntegrationPoint> out;
  out.reserve(rule.points.size() * rule.points.size() * rule.points.size());
  // zeta outermost, xi innermost, as CalculiX orders its integration points
  for (std::size_t k = 0; k < rule.points.size(); ++k)
    for (std::size_t j = 0; j < rule.points.size(); ++j)
      for (std::size_t i = 0; i < rule.points.size(); ++i)
        out.push_back({Eigen::Vector3d(rule.points[i], rule.points[j], rule.points[k]),
                       rule.weights[i] * rule.weights[j] * rule.weights[k]});
  return out;
}

}  // namespace myofem::fem
