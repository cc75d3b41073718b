#pragma once
/// @file element_matrices.hpp
/// Element-level integrals of the 20-node brick in the reference
/// configuration: linear stiffness, consistent and HRZ-lumped mass, and the
/// consistent body-force vector. All act on node-major element vectors
/// (node 0 x, y, z, node 1 x, y, z, ...).

#include <Eigen/Core>

#include <vector>

#include "fem/element_geometry.hpp"
#include "fem/hex20.hpp"
#include "fem/linear_elastic.hpp"

namespace myofem::fem {

/// Linear stiffness K_e = sum_q B^T D B det(J) w, dyne/cm.
/// @param[in] shapes reference shape data at the integration points
/// @param[in] elasticity 6 x 6 Voigt elasticity matrix, dyne/cm^2
/// @param[out] stiffness 60 x 60
void element_stiffness(const std::vector<PointShape>& shapes, const ElasticityMatrix& elasticity,
                       hex20::ElementMatrix& stiffness);

/// Consistent mass M_e = rho sum_q N N^T det(J) w (per direction), g.
void element_consistent_mass(const std::vector<PointShape>& shapes, double density,
                             hex20::ElementMatrix& mass);

/// HRZ (Hinton-Rock-Zienkiewicz) lumped mass: the consistent diagonal scaled
/// so that each direction carries the element's total mass. Row-sum lumping
/// would give this element negative corner masses; HRZ keeps all positive.
/// @param[out] lumped 60 diagonal entries, g
void element_lumped_mass(const std::vector<PointShape>& shapes, double density,
                         hex20::ElementVector& lumped);

/// Consistent body force f_e = rho g sum_q N det(J) w, dyne.
/// @param[in] acceleration body acceleration, cm/s^2
void element_body_force(const std::vector<PointShape>& shapes, double density,
                        const Eigen::Vector3d& acceleration, hex20::ElementVector& force);

/// Element volume, cm^3.
double element_volume(const std::vector<PointShape>& shapes);

}  // namespace myofem::fem
