#pragma once
/// @file nodal_stress.hpp
/// The von Mises equivalent of the Cauchy stress at the mesh's nodes, for
/// showing stress on a surface: evaluated at each element's own nodes (its
/// shape functions' gradients there), the tensors averaged over the elements
/// that share a node, then their von Mises equivalent. The stress is each material's own:
/// - linear: \f$ \sigma = \lambda\,\mathrm{tr}\,\varepsilon\, I + 2\mu\varepsilon \f$,
///   \f$ \varepsilon = \mathrm{sym}\,\nabla u \f$;
/// - corotational: the same on the displacement in the element's frame
///   rotated by R, the rotation of F at its centre (as the element is
///   assembled), turned back: \f$ R \sigma_{local} R^T \f$;
/// - neo-Hookean: \f$ \sigma = J^{-1} F S F^T \f$ (hyperelastic.hpp).

#include <Eigen/Core>

#include <optional>

#include "fem/elastic_body.hpp"
#include "fem/mesh.hpp"
#include "fem/nonlinear_elasticity.hpp"

namespace myofem::fem {

/// \f$ \sqrt{\tfrac12[(\sigma_1-\sigma_2)^2 + (\sigma_2-\sigma_3)^2 + (\sigma_3-\sigma_1)^2]} \f$
/// of a symmetric stress, from its components.
double von_mises(const Eigen::Matrix3d& stress);

/// The Cauchy stress of one element at natural point xi, dyne/cm^2.
/// @param[in] coords 20 x 3 reference node coordinates, cm
/// @param[in] displacement 20 x 3 node displacements, cm
/// @param[in] model nullopt: linear elasticity
/// Where the element is inverted at xi (det F <= 0) the stress is zero.
Eigen::Matrix3d element_cauchy_stress(const hex20::NodeCoords& coords, const hex20::NodeCoords& displacement,
                                      const Eigen::Vector3d& xi, const MaterialConstants& material,
                                      const std::optional<NonlinearModel>& model);

/// #nodes von Mises stresses, dyne/cm^2: of the mean over the elements at
/// each node of element_cauchy_stress at that node's natural point.
/// @param[in] displacement full 3n, cm
Eigen::VectorXd nodal_von_mises(const Mesh& mesh, const MaterialConstants& material,
                                const std::optional<NonlinearModel>& model, const Eigen::VectorXd& displacement);

}  // namespace myofem::fem
