#pragma once
/// @file blended_penalty.hpp
/// The penalty energy of one point against the triangles of another body
/// that lie near it, blended so that the force stays continuous where the
/// closest triangle changes. With the candidates t (every triangle within a
/// few blend widths of the closest), delta_t the point's distance to t on
/// the side it is on (the closest's sign s times |d_t|), P the penalty law's
/// energy and eps the blend width:
///   E = sum_t w_t P(delta_t),   w = softmax(a),   a_t = -delta_t^2 / eps^2.
/// One candidate (a point over a face, the common case) gives E = P(d), the
/// colliders' law exactly. Where two are nearly as close (the medial axis
/// of a concave crease: a point resting in a valley of a deforming body,
/// which the point's own load presses into it) the closest-point force
/// would jump from one face's normal to the other's, and CVODE's steps
/// collapse on the jump; blended, it turns over a band instead. The weights
/// use squared distances so that coplanar neighbours (a triangle next to the
/// closest on a flat face) count only within eps of their shared edge,
/// whatever the depth: the surface stays flat to within ~eps^2 / |d|.
///
/// E is a function of the distances alone, hence of relative positions: its
/// gradient sums to zero and has no moment, and its Hessian is symmetric.
/// With gamma_t, Gamma_t the gradient and Hessian of delta_t,
/// a'_t = -2 delta_t / eps^2, a''_t = -2 / eps^2, abar = sum w_t a'_t gamma_t:
///   grad E = sum_t w_t c_t gamma_t,   c_t = P'_t + (P_t - E) a'_t
///   hess E = sum_t w_t b_t gamma_t gamma_t^T - G abar^T - abar G^T + sum_t w_t c_t Gamma_t,
///   b_t = P''_t + 2 a'_t P'_t + (P_t - E)(a''_t + a'_t^2),   G = grad E.

#include <Eigen/Core>

#include <vector>

#include "contact/penalty_law.hpp"

namespace myofem::contact {

/// One candidate triangle, in the point's local coordinates y (the point,
/// then the nodes of all candidates: 3 (1 + #nodes) entries).
struct PenaltyCandidate {
  double distance = 0.0;     ///< delta_t, cm
  Eigen::VectorXd gradient;  ///< d delta_t / dy
  Eigen::MatrixXd hessian;   ///< d^2 delta_t / dy^2 (unused without the Hessian)
};

struct BlendedPenalty {
  double energy = 0.0;       ///< E, erg
  Eigen::VectorXd gradient;  ///< dE/dy (the force on y is minus it), dyne
  Eigen::MatrixXd hessian;   ///< d^2E/dy^2, dyne/cm (empty without)
  Eigen::VectorXd normal;    ///< sum_t w_t gamma_t: the blended distance gradient (damping acts along it)
};

/// @param[in] law the penalty law; @param[in] blend eps > 0, cm
/// @param[in] candidates at least one, all of one local size
/// @param[in] with_hessian false leaves the Hessian empty (forces only)
BlendedPenalty blended_penalty(const PenaltyLaw& law, double blend, const std::vector<PenaltyCandidate>& candidates,
                               bool with_hessian);

}  // namespace myofem::contact
