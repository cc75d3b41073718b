#pragma once
/// @file linear_elastic.hpp
/// Isotropic linear elasticity, the paper's material.

#include <Eigen/Core>

namespace myofem::fem {

/// 6 x 6 elasticity matrix in Voigt order (xx, yy, zz, xy, yz, xz) acting on
/// engineering shear strains (gamma = 2 epsilon), dyne/cm^2.
using ElasticityMatrix = Eigen::Matrix<double, 6, 6>;

/// Lame parameters from Young's modulus and Poisson's ratio.
struct Lame {
  double lambda;  ///< dyne/cm^2
  double mu;      ///< shear modulus, dyne/cm^2
};
Lame lame_parameters(double youngs_modulus, double poisson_ratio);

/// Isotropic elasticity matrix.
/// @param[in] youngs_modulus E > 0, dyne/cm^2
/// @param[in] poisson_ratio -1 < nu < 0.5
ElasticityMatrix isotropic_elasticity(double youngs_modulus, double poisson_ratio);

}  // namespace myofem::fem
