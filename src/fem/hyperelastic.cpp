#include "fem/hyperelastic.hpp"

#include <Eigen/LU>

#include <cmath>

namespace myofem::fem {

namespace {

/// Voigt index pairs (xx, yy, zz, xy, yz, xz).
constexpr int voigt_pairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};

}  // namespace

NeoHookean neo_hookean_from_youngs(double youngs_modulus, double poisson_ratio) {
  const double mu = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  const double kappa = youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio));
  return {0.5 * mu, 2.0 / kappa};
}

bool neo_hookean_energy(const NeoHookean& law, const Eigen::Matrix3d& deformation_gradient,
                        double& energy) {
  const double jac = deformation_gradient.determinant();
  if (!(jac > 0.0)) return false;
  const double i1 = deformation_gradient.squaredNorm();  // tr(F^T F)
  const double i1_bar = std::pow(jac, -2.0 / 3.0) * i1;
  energy = law.c10 * (i1_bar - 3.0) + (jac - 1.0) * (jac - 1.0) / law.d1;
  return true;
}

bool neo_hookean_stress(const NeoHookean& law, const Eigen::Matrix3d& deformation_gradient,
                        Eigen::Matrix3d& stress) {
  const double jac = deformation_gradient.determinant();
  if (!(jac > 0.0)) return false;
  const Eigen::Matrix3d right_cauchy_green = deformation_gradient.transpose() * deformation_gradient;
  const Eigen::Matrix3d c_inv = right_cauchy_green.inverse();
  const double i1 = right_cauchy_green.trace();
  const double mu = 2.0 * law.c10;
  const double kappa = 2.0 / law.d1;
  const double mu_bar = mu * std::pow(jac, -2.0 / 3.0);
  stress = mu_bar * (Eigen::Matrix3d::Identity() - (i1 / 3.0) * c_inv) +
           kappa * jac * (jac - 1.0) * c_inv;
  return true;
}

bool neo_hookean_tangent(const NeoHookean& law, const Eigen::Matrix3d& deformation_gradient,
                         VoigtMatrix& tangent) {
  const double jac = deformation_gradient.determinant();
  if (!(jac > 0.0)) return false;
  const Eigen::Matrix3d right_cauchy_green = deformation_gradient.transpose() * deformation_gradient;
  const Eigen::Matrix3d c_inv = right_cauchy_green.inverse();
  const double i1 = right_cauchy_green.trace();
  const double mu_bar = 2.0 * law.c10 * std::pow(jac, -2.0 / 3.0);
  const double kappa = 2.0 / law.d1;

  // coefficients of C^-1 (x) C^-1, (I (x) C^-1 + C^-1 (x) I) and I_{C^-1}
  const double a_cc = mu_bar * 2.0 * i1 / 9.0 + kappa * (2.0 * jac * jac - jac);
  const double a_ic = -mu_bar * 2.0 / 3.0;
  const double a_sym = mu_bar * 2.0 * i1 / 3.0 - 2.0 * kappa * (jac * jac - jac);
  for (int a = 0; a < 6; ++a) {
    const int i = voigt_pairs[a][0], j = voigt_pairs[a][1];
    const double delta_ij = i == j ? 1.0 : 0.0;
    for (int b = 0; b < 6; ++b) {
      const int k = voigt_pairs[b][0], l = voigt_pairs[b][1];
      const double delta_kl = k == l ? 1.0 : 0.0;
      tangent(a, b) = a_cc * c_inv(i, j) * c_inv(k, l) +
                      a_ic * (delta_ij * c_inv(k, l) + c_inv(i, j) * delta_kl) +
                      a_sym * 0.5 * (c_inv(i, k) * c_inv(j, l) + c_inv(i, l) * c_inv(j, k));
    }
  }
  return true;
}

VoigtVector to_voigt(const Eigen::Matrix3d& tensor) {
  VoigtVector v;
  for (int a = 0; a < 6; ++a) v[a] = tensor(voigt_pairs[a][0], voigt_pairs[a][1]);
  return v;
}

}  // namespace myofem::fem
