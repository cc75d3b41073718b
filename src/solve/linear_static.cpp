#include "solve/linear_static.hpp"

#include "solve/sparse_cholesky.hpp"

namespace myofem::solve {

Eigen::VectorXd solve_linear_static(const fem::ElasticBody& body, const Eigen::VectorXd& external_force,
                                    const Eigen::VectorXd& prescribed) {
  Eigen::VectorXd constrained = Eigen::VectorXd::Zero(body.dofs().num_full());
  for (int dof = 0; dof < body.dofs().num_full(); ++dof)
    if (body.dofs().is_fixed(dof)) constrained[dof] = prescribed[dof];
  const Eigen::VectorXd rhs = external_force - body.stiffness_times(constrained);
  SparseCholesky cholesky;
  cholesky.factorize(body.stiffness());
  return body.dofs().expand(cholesky.solve(rhs), constrained);
}

}  // namespace myofem::solve
