#include "solve/cvode_integrator.hpp"

// The driver: CVODE's set-up, stepping, stop times and restarts. Its parts,
// one idea each: reduced_linear_solver (the reduced Newton solver's CVODE
// forms), klu_linear_solver, custom_linear_solver (the one builder of
// SUNDIALS operation tables), cvode_options, cvode_failure (what the C
// callbacks catch; none lets an exception through), integrator_stats.

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "solve/cvode_failure.hpp"
#include "solve/cvode_options.hpp"
#include "solve/dense_first_order_jacobian.hpp"
#include "solve/klu_linear_solver.hpp"
#include "solve/reduced_linear_solver.hpp"
#include "solve/sparse_cholesky.hpp"
#include "solve/step_orders.hpp"
#include "solve/sundials_handles.hpp"
#include "solve/vector_kernels.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

namespace {

bool is_identity(const SparseMatrix& matrix) {
  for (Eigen::Index k = 0; k < matrix.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(matrix, k); it; ++it)
      if (it.value() != (it.row() == it.col() ? 1.0 : 0.0)) return false;
  // every diagonal entry stored (a missing one is a zero)
  Eigen::Index diagonal = 0;
  for (Eigen::Index k = 0; k < matrix.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(matrix, k); it; ++it) diagonal += it.row() == it.col();
  return diagonal == matrix.rows();
}

}  // namespace

struct CvodeIntegrator::Impl {
  Impl(const SecondOrderSystem& system, const IntegratorOptions& options)
      : system(system), options(options), size(system.size()), force(size), displacement(size),
        velocity(size), acceleration(size) {
    MYOFEM_PROFILE_SCOPE("solve.setup");
    if (system.mass().rows() != size || system.mass().cols() != size)
      throw std::invalid_argument("CvodeIntegrator: mass() is not size() x size()");
    mass_solver.factorize(system.mass());
    identity_mass = is_identity(system.mass());
    if (options.method == IntegratorOptions::Method::bdf &&
        options.linear_solver == IntegratorOptions::LinearSolver::klu)
      klu.emplace(system);
    else if (options.method == IntegratorOptions::Method::bdf &&
             options.linear_solver != IntegratorOptions::LinearSolver::dense &&
             options.linear_solver != IntegratorOptions::LinearSolver::dense_tangents)
      reduced.emplace(system, mass_solver, options, errors);
  }

  bool uses_reduced_solver() const { return reduced.has_value(); }
  bool uses_direct_reduced_solver() const {
    return reduced && (options.linear_solver == IntegratorOptions::LinearSolver::reduced ||
                      options.linear_solver == IntegratorOptions::LinearSolver::dense_reduced);
  }
  bool uses_dense_solver() const {
    return options.method == IntegratorOptions::Method::bdf &&
           (options.linear_solver == IntegratorOptions::LinearSolver::dense ||
            options.linear_solver == IntegratorOptions::LinearSolver::dense_tangents);
  }

  bool uses_klu_solver() const { return klu.has_value(); }

  void require_initialized() const {
    if (!cvode) throw std::logic_error("CvodeIntegrator: call initialize() first");
  }

  void load_state(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    if (u.size() != size || v.size() != size)
      throw std::invalid_argument("CvodeIntegrator: the state must have size() displacements and velocities");
    auto y = serial_view(state.get());
    y.head(size) = u;
    y.tail(size) = v;
    start_time = t;
    last_output_time = t;
  }

  void create(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0) {
    try {
      configure(t0, u0, v0);
    } catch (...) {
      release();  // never leave a half-configured CVODE behind
      throw;
    }
  }

  // frees the SUNDIALS objects, CVODE memory first and the context last
  void release() noexcept {
    cvode.reset();
    nonlinear_solver.reset();
    linear_solver.reset();
    if (klu) klu->detach();
    if (reduced) reduced->detach();
    dense_matrix.reset();
    output.reset();
    state.reset();
    context.reset();
  }

  void configure(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0) {
    context = make_context();
    const long length = 2L * size;
    state = make_serial_vector(length, context.get());
    output = make_serial_vector(length, context.get());
    if (options.own_vector_kernels) {
      // before CVodeInit: the vectors CVODE clones from the state take its kernels
      install_vector_kernels(state.get());
      install_vector_kernels(output.get());
    }
    load_state(t0, u0, v0);

    const bool bdf = options.method == IntegratorOptions::Method::bdf;
    cvode = make_cvode_memory(bdf ? CV_BDF : CV_ADAMS, context.get());
    void* memory = cvode.get();
    check_sundials(CVodeInit(memory, &Impl::rhs_callback, t0, state.get()), "CVodeInit");
    check_sundials(CVodeSetUserData(memory, this), "CVodeSetUserData");
    check_sundials(CVodeSetErrHandlerFn(memory, &CallbackErrors::record_message, &errors), "CVodeSetErrHandlerFn");
    apply_integrator_options(memory, options, size, context.get());

    if (uses_direct_reduced_solver()) {
      reduced->attach_direct(memory, context.get(), &Impl::reduced_linsys_callback);
      apply_setup_frequencies(memory, options);
    } else if (uses_reduced_solver()) {
      reduced->attach_embedded(memory, context.get());
    } else if (uses_klu_solver()) {
      klu->attach(memory, state.get(), context.get(), &Impl::klu_linsys_callback);
      apply_setup_frequencies(memory, options);
    } else if (uses_dense_solver()) {
      dense_matrix = make_dense_matrix(length, length, context.get());
      linear_solver = make_dense_linear_solver(state.get(), dense_matrix.get(), context.get());
      check_sundials(CVodeSetLinearSolver(memory, linear_solver.get(), dense_matrix.get()), "CVodeSetLinearSolver",
                     SundialsFlagTable::cvode_linear_solver);
      if (options.linear_solver == IntegratorOptions::LinearSolver::dense_tangents) {
        dense_jacobian.emplace(system);
        check_sundials(CVodeSetJacFn(memory, &Impl::jacobian_callback), "CVodeSetJacFn",
                       SundialsFlagTable::cvode_linear_solver);
      }
      apply_setup_frequencies(memory, options);
    } else {
      // Adams: functional iteration, no Anderson acceleration
      nonlinear_solver = make_fixed_point_solver(state.get(), 0, context.get());
      check_sundials(CVodeSetNonlinearSolver(memory, nonlinear_solver.get()), "CVodeSetNonlinearSolver");
    }
  }

  void restart(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    accumulated = cvode_counters();
    step_orders.restarted(cvode.get());
    load_state(t, u, v);
    check_sundials(CVodeReInit(cvode.get(), t, state.get()), "CVodeReInit");
    if (reduced) reduced->newton().restart();
    // a stop time landed on without CV_TSTOP_RETURN stays set in CVODE 6.4,
    // which then refuses to start at it (CV_ILL_INPUT): push it out of the way
    // (6.4 has no CVodeClearStopTime)
    if (cvode_stop_pending && cvode_stop_time <= t) {
      check_sundials(CVodeSetStopTime(cvode.get(), std::numeric_limits<double>::max()), "CVodeSetStopTime");
      cvode_stop_pending = false;
    }
    if (stop_time && *stop_time <= t) stop_time.reset();
  }

  // CVODE's counters since the last (re)start, added to those before it
  IntegratorStats cvode_counters() const {
    IntegratorStats counters = accumulated;
    if (!cvode) return counters;
    add_cvode_counters(cvode.get(), uses_dense_solver(),
                       options.method == IntegratorOptions::Method::bdf && options.stability_limit_detection,
                       counters);
    return counters;
  }

  IntegratorStats stats() const {
    IntegratorStats result = cvode_counters();
    result.steps_at_order = step_orders.counts(cvode.get());
    if (klu) {
      result.linear_setups = klu->num_setups();
      result.factorizations = klu->num_setups();  // each setup is one KLU (re)factorisation
      result.jacobian_evals = klu->num_tangent_evaluations();
    }
    if (reduced) {
      // our solver's counters already span restarts
      const ReducedNewtonSolver& newton = reduced->newton();
      result.linear_setups = newton.num_setups();
      result.factorizations = newton.num_factorizations();
      result.jacobian_evals = newton.num_tangent_evaluations();
    }
    return result;
  }

  double internal_time() const {
    double time = 0.0;
    check_sundials(CVodeGetCurrentTime(cvode.get(), &time), "CVodeGetCurrentTime");
    return time;
  }

  long internal_steps() const {
    long steps = 0;
    check_sundials(CVodeGetNumSteps(cvode.get(), &steps), "CVodeGetNumSteps");
    return steps;
  }

  // whether the internal steps have reached t, up to CVODE's own roundoff
  // fuzz (a stop time is landed on to within a few ulp)
  bool reached(double t) const {
    double last_step = 0.0;
    check_sundials(CVodeGetLastStep(cvode.get(), &last_step), "CVodeGetLastStep");
    const double time = internal_time();
    const double fuzz = 100.0 * std::numeric_limits<double>::epsilon() * (std::abs(time) + std::abs(last_step));
    return t <= time + fuzz;
  }

  void advance_to(double t) {
    // one internal step per CVode call (CV_ONE_STEP; steps never forced onto
    // t), so that a stalled integration is stopped at once instead of after
    // max_num_steps ever smaller steps towards a state the system rejects
    errors.clear();
    long steps = 0;
    while (!reached(t)) {
      if (++steps > options.max_num_steps)
        throw_failure(cvode_flag_name(CV_TOO_MUCH_WORK) + " (took max_num_steps = " +
                      std::to_string(options.max_num_steps) + " internal steps towards t = " + format_time(t) + " s)");
      // CVODE sizes its first step after a (re)start by the distance to the
      // tout it is given: hand it the stop time (the next kink or the end),
      // not the output time, so that the steps do not depend on the outputs
      const double horizon = cvode_stop_pending ? cvode_stop_time : t;
      double returned = 0.0;
      const int flag = CVode(cvode.get(), horizon, output.get(), &returned, CV_ONE_STEP);
      if (flag < 0) throw_failure(describe_cvode_failure(flag));
      if (flag == CV_TSTOP_RETURN)
        cvode_stop_pending = false;  // CVODE 6.4 clears its stop time; the landing step may be short
      else
        check_stall();
    }
    if (stop_time && reached(*stop_time)) stop_time.reset();
    errors.clear_recoverable();
  }

  // steps below ~1e-13 |t| no longer advance the time: the system keeps
  // rejecting every state ahead (CVODE itself would only warn "t + h = t")
  void check_stall() {
    constexpr double stall_factor = 1000.0;
    double last_step = 0.0;
    check_sundials(CVodeGetLastStep(cvode.get(), &last_step), "CVodeGetLastStep");
    const double time = internal_time();
    if (std::abs(last_step) <= stall_factor * std::numeric_limits<double>::epsilon() * std::abs(time))
      throw_failure("the step size fell to " + format_time(std::abs(last_step)) + " s: the integration stalled");
  }

  [[noreturn]] void throw_failure(const std::string& cause) {
    double reached_time = std::numeric_limits<double>::quiet_NaN();
    CVodeGetCurrentTime(cvode.get(), &reached_time);
    errors.throw_failure(reached_time, cause);
  }

  // --- callbacks: no exception leaves them ------------------------------------

  // y' = [v; M^-1 f(t, u, v)]
  int evaluate_rhs(double t, N_Vector y, N_Vector y_dot) {
    MYOFEM_PROFILE_SCOPE("solve.rhs");
    step_orders.observe(cvode.get());  // each step attempt begins here
    const auto state_view = serial_view(y);
    auto derivative = serial_view(y_dot);
    displacement = state_view.head(size);
    velocity = state_view.tail(size);
    system.force(t, displacement, velocity, force);
    {
      MYOFEM_PROFILE_SCOPE("solve.mass_solve");
      if (identity_mass)
        acceleration = force;
      else
        mass_solver.solve_in_place(force, acceleration);
    }
    if (!acceleration.allFinite())
      throw SolverError("the force is not finite (NaN or Inf) at t = " + format_time(t) + " s");
    derivative.head(size) = velocity;
    derivative.tail(size) = acceleration;
    return 0;
  }

  static Impl& from(void* data) { return *static_cast<Impl*>(data); }

  // dense_tangents: J = [[0, I], [-M^-1 K, -M^-1 D]] from the system's tangents
  static int jacobian_callback(realtype t, N_Vector y, N_Vector, SUNMatrix jacobian, void* user_data, N_Vector,
                               N_Vector, N_Vector) {
    Impl& impl = from(user_data);
    return impl.errors.guarded(
        [&] {
          MYOFEM_PROFILE_SCOPE("solve.jacobian");
          impl.dense_jacobian->evaluate(t, serial_view(y), impl.mass_solver, SM_CONTENT_D(jacobian)->data);
          return 0;
        },
        1, -1);
  }

  static int rhs_callback(realtype t, N_Vector y, N_Vector y_dot, void* user_data) {
    Impl& impl = from(user_data);
    return impl.errors.guarded([&] { return impl.evaluate_rhs(t, y, y_dot); }, 1, -1);
  }

  static int reduced_linsys_callback(realtype t, N_Vector y, N_Vector, SUNMatrix, booleantype jacobian_ok,
                                     booleantype* jacobian_current, realtype gamma, void* user_data, N_Vector,
                                     N_Vector, N_Vector) {
    Impl& impl = from(user_data);
    return impl.errors.guarded(
        [&] { return impl.reduced->setup_linear_system(t, y, jacobian_ok, jacobian_current, gamma); }, 1, -1);
  }

  static int klu_linsys_callback(realtype t, N_Vector y, N_Vector, SUNMatrix matrix, booleantype jacobian_ok,
                                 booleantype* jacobian_current, realtype gamma, void* user_data, N_Vector, N_Vector,
                                 N_Vector) {
    Impl& impl = from(user_data);
    return impl.errors.guarded(
        [&] { return impl.klu->setup_linear_system(t, y, jacobian_ok, jacobian_current, gamma, matrix); }, 1, -1);
  }

  // --- data -------------------------------------------------------------------

  const SecondOrderSystem& system;
  IntegratorOptions options;
  int size;
  SparseCholesky mass_solver;
  bool identity_mass = false;  // M = I exactly (a projection onto an M-orthonormal basis): no solve
  std::optional<DenseFirstOrderJacobian> dense_jacobian;  // bdf + dense_tangents only

  // scratch for the RHS, n each
  Eigen::VectorXd force, displacement, velocity, acceleration;

  double start_time = 0.0;
  double last_output_time = 0.0;
  std::optional<double> stop_time;  // the caller's stop time until the steps reach it
  double cvode_stop_time = 0.0;     // CVODE's, active while cvode_stop_pending
  bool cvode_stop_pending = false;
  IntegratorStats accumulated;  // CVODE's counters before the last restart
  StepOrderTally step_orders;   // spans restarts itself

  CallbackErrors errors;  // what the callbacks caught, reported when CVode returns

  // SUNDIALS objects: the context first and CVODE memory last, so that CVODE
  // is freed first and the context last
  SunContext context;
  SunVector state;   // initial state handed to CVodeInit / CVodeReInit
  SunVector output;  // dense output
  SunMatrix dense_matrix;
  // bdf + reduced, reduced_embedded or dense_reduced (its SUNDIALS objects once attached)
  std::optional<ReducedLinearSolver> reduced;
  std::optional<KluLinearSolver> klu;  // bdf + klu only, likewise
  SunLinearSolver linear_solver;
  SunNonlinearSolver nonlinear_solver;
  CvodeMemory cvode;
};

CvodeIntegrator::CvodeIntegrator(const SecondOrderSystem& system, const IntegratorOptions& options)
    : m_impl(std::make_unique<Impl>(system, options)) {}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

void CvodeIntegrator::initialize(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0) {
  Impl& impl = *m_impl;
  if (impl.cvode) {
    // a fresh start: no stop time, no stats
    impl.restart(t0, u0, v0);
    if (impl.cvode_stop_pending) {
      check_sundials(CVodeSetStopTime(impl.cvode.get(), std::numeric_limits<double>::max()), "CVodeSetStopTime");
      impl.cvode_stop_pending = false;
    }
    impl.stop_time.reset();
    impl.accumulated = IntegratorStats{};
    impl.step_orders.clear();
    if (impl.reduced) impl.reduced->newton().reset_counters();
    if (impl.klu) impl.klu->reset_counters();
    return;
  }
  impl.create(t0, u0, v0);
}

void CvodeIntegrator::reinitialize(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  if (!m_impl->cvode) {
    m_impl->create(t, u, v);
    return;
  }
  m_impl->restart(t, u, v);
}

void CvodeIntegrator::set_stop_time(double t_stop) {
  m_impl->require_initialized();
  if (!(t_stop > m_impl->internal_time()))
    throw std::invalid_argument("CvodeIntegrator: the stop time " + format_time(t_stop) +
                                " s is not ahead of the time reached, " + format_time(m_impl->internal_time()) + " s");
  check_sundials(CVodeSetStopTime(m_impl->cvode.get(), t_stop), "CVodeSetStopTime");
  m_impl->stop_time = t_stop;
  m_impl->cvode_stop_time = t_stop;
  m_impl->cvode_stop_pending = true;
}

void CvodeIntegrator::solution_at(double t, Eigen::VectorXd& u, Eigen::VectorXd& v) {
  Impl& impl = *m_impl;
  impl.require_initialized();
  if (t < impl.last_output_time)
    throw std::invalid_argument("CvodeIntegrator: output time " + format_time(t) + " s is before the previous one, " +
                                format_time(impl.last_output_time) + " s");
  if (impl.stop_time && t > *impl.stop_time)
    throw std::invalid_argument("CvodeIntegrator: output time " + format_time(t) + " s is beyond the stop time " +
                                format_time(*impl.stop_time) + " s");
  const int n = impl.size;
  u.resize(n);
  v.resize(n);
  if (t == impl.start_time && impl.internal_steps() == 0) {
    // no step yet: CVODE's interpolant is not formed (h = 0)
    const auto y = serial_view(impl.state.get());
    u = y.head(n);
    v = y.tail(n);
    return;
  }
  if (!impl.reached(t)) impl.advance_to(t);
  check_sundials(CVodeGetDky(impl.cvode.get(), t, 0, impl.output.get()), "CVodeGetDky");
  const auto y = serial_view(impl.output.get());
  u = y.head(n);
  v = y.tail(n);
  impl.last_output_time = t;
}

double CvodeIntegrator::current_time() const {
  m_impl->require_initialized();
  return m_impl->internal_time();
}

IntegratorStats CvodeIntegrator::stats() const { return m_impl->stats(); }

const IntegratorOptions& CvodeIntegrator::options() const { return m_impl->options; }

}  // namespace myofem::solve
