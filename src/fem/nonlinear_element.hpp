#pragma once
/// @file nonlinear_element.hpp
/// Large-deformation kernels of one 20-node brick: internal force and tangent
/// of the total-Lagrangian neo-Hookean element and of the corotational linear
/// element. Kernels know no element id: each returns the smallest det F over
/// its integration points and the caller, who knows the id, reports an
/// inverted element (det F <= 0) as a SolverError.
///
/// All element vectors are node-major (node 0 x, y, z, node 1 x, y, z, ...).

#include <Eigen/Core>

#include <vector>

#include "fem/element_geometry.hpp"
#include "fem/hex20.hpp"
#include "fem/hyperelastic.hpp"
#include "fem/linear_elastic.hpp"

namespace myofem::fem {

/// Polar decomposition F = R U = V R of a deformation gradient with det F > 0,
/// through the eigen-decomposition of C = F^T F (no allocation).
/// @param[out] rotation R, proper orthogonal
/// @param[out] left_stretch V = F R^T, symmetric positive definite
/// @return false (outputs untouched) when det F <= 0
bool polar_decomposition(const Eigen::Matrix3d& deformation_gradient, Eigen::Matrix3d& rotation,
                         Eigen::Matrix3d& left_stretch);

/// Total-Lagrangian neo-Hookean element (see hyperelastic.hpp):
///   \f$ f_{int} = \sum_q B_L^T S\, \det J_q w_q \f$,
///   \f$ K_t = \sum_q (B_L^T \mathbb{C} B_L + G^T S G \otimes I_3) \det J_q w_q \f$
/// with \f$ F = I + u^T \partial N / \partial X \f$ and B_L the
/// Green-Lagrange strain-displacement matrix at F. K_t is the consistent
/// (exact) derivative of f_int and symmetric (material plus geometric part).
/// @param[in] shapes reference shape data at the integration points (not kept)
/// @param[in] displacement 20 x 3 nodal displacements, cm
/// @param[out] force 60 internal force, dyne
/// @param[out] tangent 60 x 60 df/du, dyne/cm; null to skip
/// @return min det F over the integration points; when <= 0 the element is
///   inverted, the loop stops there and the outputs are unspecified
double neo_hookean_element(const std::vector<PointShape>& shapes, const NeoHookean& law,
                           const hex20::NodeCoords& displacement, hex20::ElementVector& force,
                           hex20::ElementMatrix* tangent);

/// The constant data of one corotational element, built once.
struct CorotationalElement {
  hex20::ElementMatrix stiffness;          ///< K0, linear stiffness, dyne/cm
  hex20::NodeCoords reference_coords;      ///< X, 20 x 3, cm
  hex20::ShapeGradients centre_gradients;  ///< dN_i/dX_j at xi = 0, 1/cm
};

/// Builds K0 and the centre gradients of the element with reference nodes `coords`.
/// @param[in] elasticity 6 x 6 Voigt elasticity, dyne/cm^2
CorotationalElement make_corotational_element(const hex20::NodeCoords& coords,
                                              const std::vector<PointShape>& shapes,
                                              const ElasticityMatrix& elasticity);

/// Corotational linear element with one rotation per element: R is the
/// rotation of the polar decomposition of F at the element centre
/// (xi = 0), and
///   \f$ f = \hat R K_0 (\hat R^T x - X) \f$, \f$ \hat R = \mathrm{diag}(R, ..., R) \f$,
/// x = X + u. One rotation per element (not per point) keeps f a function of
/// the nodes only through one 3 x 3 rotation, so the consistent tangent stays cheap:
///   \f$ K_t = \hat R K_0 \hat R^T + (\hat R K_0 \hat R^T [x]_\times - [\hat R g]_\times)\,\Omega \f$,
/// g = K0 (R^T x - X), [x]_x and [R g]_x the 60 x 3 stacks of nodal cross-product
/// matrices, and \f$ \delta\omega = \Omega\,\delta x \f$ the spin of R,
/// \f$ \Omega_a = (\operatorname{tr}V\, I - V)^{-1} [R\, \partial N_a/\partial X]_\times \f$.
/// This is the exact derivative of f (Newton converges quadratically); it is
/// NOT symmetric in general (f derives from no potential with this R), so
/// factor with LU. The common approximation \f$ \hat R K_0 \hat R^T \f$ is
/// its first term.
/// @param[in] element built by make_corotational_element (not kept)
/// @param[in] shapes reference shape data, only for the det F check
/// @param[in] displacement 20 x 3 nodal displacements, cm
/// @param[out] force 60 internal force, dyne
/// @param[out] tangent 60 x 60 df/du, dyne/cm; null to skip
/// @return min det F over the integration points and the centre; <= 0 means
///   inverted and the outputs are unspecified
double corotational_element(const CorotationalElement& element,
                            const std::vector<PointShape>& shapes,
                            const hex20::NodeCoords& displacement, hex20::ElementVector& force,
                            hex20::ElementMatrix* tangent);

}  // namespace myofem::fem
