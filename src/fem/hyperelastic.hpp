#pragma once
/// @file hyperelastic.hpp
/// The compressible neo-Hookean law in the CalculiX/Abaqus NEO HOOKE form,
///   \f$ W = C_{10} (\bar I_1 - 3) + (J - 1)^2 / D_1 \f$,
///   \f$ \bar I_1 = J^{-2/3} \operatorname{tr} C \f$, \f$ J = \det F \f$,
/// with \f$ C_{10} = \mu / 2 \f$, \f$ D_1 = 2 / \kappa \f$ from E and nu, as
/// small pure functions: energy, second Piola-Kirchhoff stress and material
/// tangent are separate calls. Each takes the deformation gradient F rather
/// than C = F^T F, because C cannot tell an inverted point (J < 0) from a
/// sound one; each returns false, leaving its output untouched, when J <= 0,
/// and the caller (who knows the element id) reports it.

#include <Eigen/Core>

namespace myofem::fem {

/// Neo-Hookean constants.
struct NeoHookean {
  double c10;  ///< C10 = mu / 2, dyne/cm^2
  double d1;   ///< D1 = 2 / kappa, cm^2/dyne
};

/// C10 = mu / 2, D1 = 2 / kappa with mu = E / (2 (1 + nu)), kappa = E / (3 (1 - 2 nu)):
/// the law's small-strain limit is isotropic Hooke with E and nu.
/// @param[in] youngs_modulus E > 0, dyne/cm^2
/// @param[in] poisson_ratio -1 < nu < 0.5
NeoHookean neo_hookean_from_youngs(double youngs_modulus, double poisson_ratio);

/// 6 Voigt entries of a symmetric tensor, order (xx, yy, zz, xy, yz, xz), as
/// linear_elastic.hpp uses.
using VoigtVector = Eigen::Matrix<double, 6, 1>;
/// 6 x 6 Voigt matrix.
using VoigtMatrix = Eigen::Matrix<double, 6, 6>;

/// Strain energy density W(F), dyne/cm^2 (= erg/cm^3, per reference volume).
/// @param[in] deformation_gradient F = dx/dX
/// @param[out] energy W
/// @return false (energy untouched) when J = det F <= 0
bool neo_hookean_energy(const NeoHookean& law, const Eigen::Matrix3d& deformation_gradient,
                        double& energy);

/// Second Piola-Kirchhoff stress \f$ S = 2\,\partial W / \partial C \f$, dyne/cm^2:
///   \f$ S = \mu J^{-2/3} (I - \tfrac{1}{3} I_1 C^{-1}) + \kappa J (J - 1) C^{-1} \f$,
///   \f$ \mu = 2 C_{10} \f$, \f$ \kappa = 2 / D_1 \f$.
/// @param[out] stress 3 x 3 symmetric S
/// @return false (stress untouched) when J <= 0
bool neo_hookean_stress(const NeoHookean& law, const Eigen::Matrix3d& deformation_gradient,
                        Eigen::Matrix3d& stress);

/// Material tangent \f$ \mathbb{C} = 2\,\partial S / \partial C = \partial S / \partial E \f$
/// (E the Green-Lagrange strain), in Voigt form acting on engineering shear
/// strains, so dS = tangent * dE_voigt and tangent(F = I) equals
/// isotropic_elasticity(E, nu). With \f$ \mathbb{I}_{C^{-1}} =
/// \tfrac12 (C^{-1}_{IK} C^{-1}_{JL} + C^{-1}_{IL} C^{-1}_{JK}) \f$:
///   \f$ \mathbb{C} = \mu J^{-2/3} [\tfrac{2}{9} I_1 C^{-1}\otimes C^{-1}
///        - \tfrac{2}{3}(I \otimes C^{-1} + C^{-1} \otimes I) + \tfrac{2}{3} I_1 \mathbb{I}_{C^{-1}}]
///        + \kappa [(2J^2 - J) C^{-1}\otimes C^{-1} - 2 (J^2 - J) \mathbb{I}_{C^{-1}}] \f$.
/// @param[out] tangent 6 x 6, symmetric, dyne/cm^2
/// @return false (tangent untouched) when J <= 0
bool neo_hookean_tangent(const NeoHookean& law, const Eigen::Matrix3d& deformation_gradient,
                         VoigtMatrix& tangent);

/// Voigt vector of a symmetric 3 x 3 tensor (tensor components, no factor 2).
VoigtVector to_voigt(const Eigen::Matrix3d& tensor);

}  // namespace myofem::fem
