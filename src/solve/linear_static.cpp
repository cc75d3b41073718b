#include "solve/linear_static.hpp"

#include <string>

#include "solve/sparse_cholesky.hpp"
#include "util/errors.hpp"
#include "util/number_format.hpp"

namespace myofem::solve {

Eigen::VectorXd solve_linear_static(const fem::ElasticBody& body, const Eigen::VectorXd& external_force,
                                    const Eigen::VectorXd& prescribed) {
  Eigen::VectorXd constrained = Eigen::VectorXd::Zero(body.dofs().num_full());
  for (int dof = 0; dof < body.dofs().num_full(); ++dof)
    if (body.dofs().is_fixed(dof)) constrained[dof] = prescribed[dof];
  const Eigen::VectorXd rhs = external_force - body.stiffness_times(constrained);
  // loads near the largest double overflow in the solve: a NaN must not reach the CSV
  if (!rhs.allFinite()) throw SolverError("static: the loads are not finite in double precision (they overflow)");
  SparseCholesky cholesky;
  cholesky.factorize(body.stiffness());
  const Eigen::VectorXd free = cholesky.solve(rhs);
  if (!free.allFinite()) {
    throw SolverError("static: the displacements overflow double precision (nodal loads up to " +
                      format_number(rhs.cwiseAbs().maxCoeff(), 3) + " dyne)");
  }
  return body.dofs().expand(free, constrained);
}

}  // namespace myofem::solve
