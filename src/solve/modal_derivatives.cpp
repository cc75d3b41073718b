#include "solve/modal_derivatives.hpp"

#include <stdexcept>

#include "solve/symmetric_part.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

namespace {

/// The symmetric part of -df/du at (u, v), or of -dg/du for the split's remainder g.
SparseMatrix symmetric_tangent(const SecondOrderSystem& system, const LinearForceSplit* split, double time,
                               const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  SparseMatrix stiffness, damping;
  if (split) {
    stiffness.resize(system.size(), system.size());
    damping.resize(system.size(), system.size());
    split->remainder_tangents(time, u, v, stiffness, damping);
  } else {
    stiffness = system.mass();
    damping = system.mass();
    system.tangents(time, u, v, stiffness, damping);
  }
  if (!system.symmetric_tangents()) symmetrize(stiffness);
  return stiffness;
}

}  // namespace

Eigen::MatrixXd modal_derivatives(const SecondOrderSystem& system, const LinearisedStiffness& stiffness, double time,
                                  const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                  const Eigen::MatrixXd& modes, int count, double step,
                                  const LinearForceSplit* split) {
  MYOFEM_PROFILE_SCOPE("reduction.modal_derivatives");
  if (count < 0 || count > modes.cols()) throw std::invalid_argument("modal_derivatives: count exceeds the modes");
  if (!(step > 0.0)) throw std::invalid_argument("modal_derivatives: the step must be > 0");
  Eigen::MatrixXd derivatives(modes.rows(), count * (count + 1) / 2);
  int column = 0;
  for (int j = 0; j < count; ++j) {
    // (K(u + h phi_j) - K(u - h phi_j)) / 2h, h moving the nodes by `step` at most
    const double largest = modes.col(j).cwiseAbs().maxCoeff();
    if (!(largest > 0.0)) throw std::invalid_argument("modal_derivatives: a mode is zero");
    const double h = step / largest;
    const SparseMatrix ahead = symmetric_tangent(system, split, time, displacement + h * modes.col(j), velocity);
    const SparseMatrix behind = symmetric_tangent(system, split, time, displacement - h * modes.col(j), velocity);
    const SparseMatrix derivative = (ahead - behind) / (2.0 * h);
    for (int i = 0; i <= j; ++i) derivatives.col(column++) = -stiffness.static_response(derivative * modes.col(i));
  }
  return derivatives;
}

}  // namespace myofem::solve
