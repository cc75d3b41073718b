#pragma once
/// @file cvode_integrator.hpp
/// Time integration of the semi-discrete equations of motion
/// \f[ M \ddot u = f(t, u, \dot u) \f]
/// (SecondOrderSystem) with SUNDIALS CVODE, on the first-order state
/// \f$ y = [u; v] \f$ (2n entries: cm, then cm/s):
/// \f[ \dot u = v, \qquad \dot v = M^{-1} f(t, u, v), \f]
/// with M constant and consistent (not diagonal), factorised once.
///
/// Stiff problems: BDF with Newton. The Newton systems \f$ (I - \gamma J) x = b \f$,
/// \f$ J = [[0, I], [-M^{-1} K, -M^{-1} D]] \f$ with K = -df/du, D = -df/dv,
/// reduce to one n x n sparse system
/// \f[ (M + \gamma D + \gamma^2 K) x_v = M b_v - \gamma K b_u, \qquad x_u = b_u + \gamma x_v, \f]
/// factorised by CHOLMOD (symmetric tangents) or sparse LU, and reused over
/// steps. A dense path (CVODE's own dense LU on the 2n system with its
/// difference-quotient Jacobian) exists to cross-check small systems.
/// Non-stiff problems: Adams with fixed-point iteration, no linear solver.
///
/// Output comes from CVODE's dense output (interpolation) at the requested
/// times; steps are never forced to land on them. Known discontinuities (an
/// activation step) are handled by the caller with set_stop_time and
/// reinitialize.

#include <Eigen/Core>

#include <memory>

#include "solve/integrator_stats.hpp"
#include "solve/second_order_system.hpp"
#include "util/integrator_options.hpp"

namespace myofem::solve {

/// CVODE's options, the [simulation] table's (plain data in util/, so that
/// the scene holds them without depending on the solvers).
using myofem::IntegratorOptions;

class CvodeIntegrator {
 public:
  /// @param[in] system the equations; only a reference is kept: `system`
  ///            must outlive the integrator and not change its size or mass
  /// @param[in] options copied
  /// Factorises the mass matrix (throws SolverError when it is not positive
  /// definite). CVODE itself is created by initialize().
  explicit CvodeIntegrator(const SecondOrderSystem& system, const IntegratorOptions& options = {});
  ~CvodeIntegrator();
  /// Movable (CVODE's callbacks refer to the heap state, not to this object);
  /// a moved-from integrator may only be destroyed or assigned to.
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Starts the integration at t0 (CVodeInit); on an initialised integrator
  /// this is reinitialize(). Resets the stats.
  /// @param[in] t0 s
  /// @param[in] u0 n, cm
  /// @param[in] v0 n, cm/s
  void initialize(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0);

  /// Restarts from a new state at time t (CVodeReInit: order 1, new step
  /// size; the stats keep accumulating). Use it after a discontinuity in
  /// the loading, e.g. at an activation step reached with set_stop_time.
  /// @param[in] t s, any value (usually the time reached)
  /// @param[in] u n, cm
  /// @param[in] v n, cm/s
  void reinitialize(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v);

  /// CVODE never steps past t_stop (CVodeSetStopTime): put it at a known
  /// discontinuity of the loading. Must lie ahead of current_time(). Once the
  /// integration reaches it, it is cleared (as CVODE 6.4 clears it); it
  /// survives reinitialize().
  /// @param[in] t_stop s
  void set_stop_time(double t_stop);

  /// The solution at time t by CVODE's dense output (CVodeGetDky). Advances
  /// only when t lies beyond the time reached, by CVODE's own step sequence
  /// (CV_ONE_STEP calls: steps are never forced onto t and overshoot it,
  /// unless a stop time is in the way). Output times must not decrease, nor
  /// lie beyond the stop time.
  /// Throws SolverError when CVODE fails, with the simulated time reached and
  /// the cause ("integration failed at t = 0.0123 s: CV_CONV_FAILURE (...)"),
  /// including the last SolverError the system threw; also when the steps
  /// stall (|h| < 1e-13 |t|, the system rejecting every state ahead) or
  /// exceed max_num_steps. An exception other than SolverError from the
  /// system is nested in it (std::rethrow_if_nested).
  /// @param[in] t s
  /// @param[out] u n, cm (resized)
  /// @param[out] v n, cm/s (resized)
  void solution_at(double t, Eigen::VectorXd& u, Eigen::VectorXd& v);

  /// The time CVODE's internal steps have reached, s (>= the last output time).
  double current_time() const;

  IntegratorStats stats() const;
  const IntegratorOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace myofem::solve
