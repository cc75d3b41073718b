#include "solve/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "solve/dense_first_order_jacobian.hpp"
#include "solve/first_order_newton_matrix.hpp"
#include "solve/reduced_newton_solver.hpp"
#include "solve/shared_pattern_product.hpp"
#include "solve/sparse_cholesky.hpp"
#include "solve/sundials_handles.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

namespace {

std::string format_time(double time) {
  std::ostringstream out;
  out.precision(6);
  out << time;
  return out.str();
}

// what a failing CVode return flag means, in words
const char* describe_cvode_flag(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK: return "took too many internal steps before reaching the output time";
    case CV_TOO_MUCH_ACC: return "the requested accuracy cannot be reached (tolerances too tight)";
    case CV_ERR_FAILURE: return "the local error test failed repeatedly or with |h| = hmin";
    case CV_CONV_FAILURE: return "the nonlinear solver failed to converge repeatedly or with |h| = hmin";
    case CV_LINIT_FAIL: return "the linear solver failed to initialise";
    case CV_LSETUP_FAIL: return "the linear solver setup failed unrecoverably";
    case CV_LSOLVE_FAIL: return "the linear solve failed unrecoverably";
    case CV_RHSFUNC_FAIL: return "the force evaluation failed unrecoverably";
    case CV_FIRST_RHSFUNC_ERR: return "the force evaluation failed at the initial state";
    case CV_REPTD_RHSFUNC_ERR: return "the force evaluation failed recoverably too many times";
    case CV_UNREC_RHSFUNC_ERR: return "the force evaluation failed and the step could not be recovered";
    case CV_NLS_FAIL: return "the nonlinear solver failed unrecoverably";
    case CV_TOO_CLOSE: return "the output time is too close to the start time";
    case CV_BAD_T: return "the output time lies outside the last step";
    case CV_ILL_INPUT: return "an input to CVODE was illegal";
    default: return "CVODE failed";
  }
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
    if (options.method == IntegratorOptions::Method::bdf &&
        options.linear_solver == IntegratorOptions::LinearSolver::klu)
      first_order_matrix.emplace(system.mass());
    else if (options.method == IntegratorOptions::Method::bdf &&
             options.linear_solver != IntegratorOptions::LinearSolver::dense &&
             options.linear_solver != IntegratorOptions::LinearSolver::dense_tangents)
      newton.emplace(system, system.mass(), mass_solver, options);
  }

  bool uses_reduced_solver() const { return newton.has_value(); }
  bool uses_direct_reduced_solver() const {
    return newton && (options.linear_solver == IntegratorOptions::LinearSolver::reduced ||
                      options.linear_solver == IntegratorOptions::LinearSolver::dense_reduced);
  }
  bool uses_dense_solver() const {
    return options.method == IntegratorOptions::Method::bdf &&
           (options.linear_solver == IntegratorOptions::LinearSolver::dense ||
            options.linear_solver == IntegratorOptions::LinearSolver::dense_tangents);
  }

  bool uses_klu_solver() const { return first_order_matrix.has_value(); }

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
    klu_solver.reset();
    klu_rhs.reset();
    sparse_matrix.reset();
    placeholder_matrix.reset();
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
    load_state(t0, u0, v0);

    const bool bdf = options.method == IntegratorOptions::Method::bdf;
    cvode = make_cvode_memory(bdf ? CV_BDF : CV_ADAMS, context.get());
    void* memory = cvode.get();
    check_sundials(CVodeInit(memory, &Impl::rhs_callback, t0, state.get()), "CVodeInit");
    check_sundials(CVodeSetUserData(memory, this), "CVodeSetUserData");
    check_sundials(CVodeSetErrHandlerFn(memory, &Impl::error_callback, this), "CVodeSetErrHandlerFn");
    if (options.atol_scale.size() > 0 && options.atol_scale.size() != size)
      throw std::invalid_argument("CvodeIntegrator: atol_scale must have size() entries");
    if (options.atol_velocity > 0.0 || options.atol_scale.size() > 0) {
      // u and v in their own units: CVODE copies the vector
      const SunVector atol = make_serial_vector(length, context.get());
      auto weights = serial_view(atol.get());
      weights.head(size).setConstant(options.atol);
      weights.tail(size).setConstant(options.atol_velocity > 0.0 ? options.atol_velocity : options.atol);
      if (options.atol_scale.size() > 0) {
        weights.head(size).array() *= options.atol_scale.array();
        weights.tail(size).array() *= options.atol_scale.array();
      }
      check_sundials(CVodeSVtolerances(memory, options.rtol, atol.get()), "CVodeSVtolerances");
    } else {
      check_sundials(CVodeSStolerances(memory, options.rtol, options.atol), "CVodeSStolerances");
    }
    if (options.nonlinear_convergence_coefficient > 0.0)
      check_sundials(CVodeSetNonlinConvCoef(memory, options.nonlinear_convergence_coefficient),
                     "CVodeSetNonlinConvCoef");
    if (options.max_newton_iterations > 0)
      check_sundials(CVodeSetMaxNonlinIters(memory, options.max_newton_iterations), "CVodeSetMaxNonlinIters");
    if (options.max_step > 0.0) check_sundials(CVodeSetMaxStep(memory, options.max_step), "CVodeSetMaxStep");
    if (options.max_order > 0) check_sundials(CVodeSetMaxOrd(memory, options.max_order), "CVodeSetMaxOrd");
    if (bdf && options.stability_limit_detection)
      check_sundials(CVodeSetStabLimDet(memory, SUNTRUE), "CVodeSetStabLimDet");
    if (options.initial_step > 0.0)
      check_sundials(CVodeSetInitStep(memory, options.initial_step), "CVodeSetInitStep");

    if (uses_direct_reduced_solver()) {
      // a "direct" solver over a placeholder matrix: CVODE decides when to set
      // up (linsys_callback assembles and factorises) and keeps its Newton
      // heuristics; the matrix carries no data
      placeholder_matrix = make_empty_matrix(context.get());
      placeholder_matrix.get()->ops->getid = &Impl::matrix_getid_op;
      placeholder_matrix.get()->ops->destroy = &Impl::matrix_destroy_op;
      linear_solver = make_empty_linear_solver(context.get());
      SUNLinearSolver solver = linear_solver.get();
      solver->content = this;  // not owned: free_op leaves it alone
      solver->ops->gettype = &Impl::gettype_direct_op;
      solver->ops->getid = &Impl::getid_op;
      solver->ops->setup = &Impl::setup_direct_op;
      solver->ops->solve = &Impl::solve_direct_op;
      solver->ops->lastflag = &Impl::lastflag_op;
      solver->ops->free = &Impl::free_op;
      check_sundials(CVodeSetLinearSolver(memory, solver, placeholder_matrix.get()), "CVodeSetLinearSolver",
                     SundialsFlagTable::cvode_linear_solver);
      check_sundials(CVodeSetLinSysFn(memory, &Impl::linsys_callback), "CVodeSetLinSysFn",
                     SundialsFlagTable::cvode_linear_solver);
      set_setup_frequencies(memory);
    } else if (uses_reduced_solver()) {
      linear_solver = make_empty_linear_solver(context.get());
      SUNLinearSolver solver = linear_solver.get();
      solver->content = this;  // not owned: free_op leaves it alone
      solver->ops->gettype = &Impl::gettype_op;
      solver->ops->getid = &Impl::getid_op;
      solver->ops->initialize = &Impl::initialize_op;
      solver->ops->setup = &Impl::setup_op;
      solver->ops->solve = &Impl::solve_op;
      solver->ops->lastflag = &Impl::lastflag_op;
      solver->ops->free = &Impl::free_op;
      check_sundials(CVodeSetLinearSolver(memory, solver, nullptr), "CVodeSetLinearSolver",
                     SundialsFlagTable::cvode_linear_solver);
    } else if (uses_klu_solver()) {
      configure_klu(memory, length);
      set_setup_frequencies(memory);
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
      set_setup_frequencies(memory);
    } else {
      // Adams: functional iteration, no Anderson acceleration
      nonlinear_solver = make_fixed_point_solver(state.get(), 0, context.get());
      check_sundials(CVodeSetNonlinearSolver(memory, nonlinear_solver.get()), "CVodeSetNonlinearSolver");
    }
  }

  // CVODE's rules for a matrix-based solver (the embedded one applies them itself)
  void set_setup_frequencies(void* memory) {
    if (options.max_steps_between_setups > 0)
      check_sundials(CVodeSetLSetupFrequency(memory, options.max_steps_between_setups), "CVodeSetLSetupFrequency");
    if (options.max_steps_between_jacobians > 0)
      check_sundials(CVodeSetJacEvalFrequency(memory, options.max_steps_between_jacobians),
                     "CVodeSetJacEvalFrequency", SundialsFlagTable::cvode_linear_solver);
    if (options.max_gamma_change > 0.0)
      check_sundials(CVodeSetDeltaGammaMaxLSetup(memory, options.max_gamma_change), "CVodeSetDeltaGammaMaxLSetup");
  }

  // SUNLinSol_KLU on the row-scaled 2n system, wrapped in a "direct" solver
  // that scales the right-hand side the same way (b_v -> M b_v)
  void configure_klu(void* memory, long length) {
    const FirstOrderNewtonMatrix& pattern = *first_order_matrix;
    sparse_matrix = make_sparse_matrix(length, length, pattern.num_nonzeros(), context.get());
    std::copy(pattern.column_starts().begin(), pattern.column_starts().end(), SM_INDEXPTRS_S(sparse_matrix.get()));
    std::copy(pattern.row_indices().begin(), pattern.row_indices().end(), SM_INDEXVALS_S(sparse_matrix.get()));
    std::fill_n(SM_DATA_S(sparse_matrix.get()), pattern.num_nonzeros(), 0.0);
    klu_solver = make_klu_linear_solver(state.get(), sparse_matrix.get(), context.get());
    klu_rhs = make_serial_vector(length, context.get());
    linear_solver = make_empty_linear_solver(context.get());
    SUNLinearSolver solver = linear_solver.get();
    solver->content = this;  // not owned: free_op leaves it alone
    solver->ops->gettype = &Impl::gettype_direct_op;
    solver->ops->getid = &Impl::getid_op;
    solver->ops->initialize = &Impl::initialize_klu_op;
    solver->ops->setup = &Impl::setup_klu_op;
    solver->ops->solve = &Impl::solve_klu_op;
    solver->ops->lastflag = &Impl::lastflag_op;
    solver->ops->free = &Impl::free_op;
    check_sundials(CVodeSetLinearSolver(memory, solver, sparse_matrix.get()), "CVodeSetLinearSolver",
                   SundialsFlagTable::cvode_linear_solver);
    check_sundials(CVodeSetLinSysFn(memory, &Impl::klu_linsys_callback), "CVodeSetLinSysFn",
                   SundialsFlagTable::cvode_linear_solver);
  }

  void restart(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    accumulated = cvode_counters();
    load_state(t, u, v);
    check_sundials(CVodeReInit(cvode.get(), t, state.get()), "CVodeReInit");
    if (newton) newton->restart();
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
    void* memory = cvode.get();
    long value = 0;
    check_sundials(CVodeGetNumSteps(memory, &value), "CVodeGetNumSteps");
    counters.steps += value;
    check_sundials(CVodeGetNumRhsEvals(memory, &value), "CVodeGetNumRhsEvals");
    counters.rhs_evals += value;
    check_sundials(CVodeGetNumNonlinSolvIters(memory, &value), "CVodeGetNumNonlinSolvIters");
    counters.newton_iters += value;
    check_sundials(CVodeGetNumNonlinSolvConvFails(memory, &value), "CVodeGetNumNonlinSolvConvFails");
    counters.newton_conv_fails += value;
    check_sundials(CVodeGetNumErrTestFails(memory, &value), "CVodeGetNumErrTestFails");
    counters.error_test_fails += value;
    if (uses_dense_solver()) {
      check_sundials(CVodeGetNumLinSolvSetups(memory, &value), "CVodeGetNumLinSolvSetups");
      counters.linear_setups += value;
      counters.factorizations += value;  // each dense setup is one LU
      check_sundials(CVodeGetNumJacEvals(memory, &value), "CVodeGetNumJacEvals",
                     SundialsFlagTable::cvode_linear_solver);
      counters.jacobian_evals += value;
      check_sundials(CVodeGetNumLinRhsEvals(memory, &value), "CVodeGetNumLinRhsEvals",
                     SundialsFlagTable::cvode_linear_solver);
      counters.jacobian_rhs_evals += value;
    }
    if (options.method == IntegratorOptions::Method::bdf && options.stability_limit_detection) {
      check_sundials(CVodeGetNumStabLimOrderReds(memory, &value), "CVodeGetNumStabLimOrderReds");
      counters.stability_order_reductions += value;
    }
    double last_step = 0.0;
    check_sundials(CVodeGetLastStep(memory, &last_step), "CVodeGetLastStep");
    counters.last_step = last_step;
    return counters;
  }

  IntegratorStats stats() const {
    IntegratorStats result = cvode_counters();
    if (first_order_matrix) {
      result.linear_setups = klu_setups;
      result.factorizations = klu_setups;  // each setup is one KLU (re)factorisation
      result.jacobian_evals = klu_tangent_evaluations;
    }
    if (newton) {
      // our solver's counters already span restarts
      result.linear_setups = newton->num_setups();
      result.factorizations = newton->num_factorizations();
      result.jacobian_evals = newton->num_tangent_evaluations();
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
    recoverable_error = nullptr;
    fatal_error = nullptr;
    cvode_message.clear();
    cvode_warning.clear();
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
      if (flag < 0) throw_failure(flag_cause(flag));
      if (flag == CV_TSTOP_RETURN)
        cvode_stop_pending = false;  // CVODE 6.4 clears its stop time; the landing step may be short
      else
        check_stall();
    }
    if (stop_time && reached(*stop_time)) stop_time.reset();
    recoverable_error = nullptr;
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

  static std::string flag_cause(int flag) {
    return cvode_flag_name(flag) + " (" + describe_cvode_flag(flag) + ")";
  }

  /// Throws SolverError "integration failed at t = <time reached> s: <cause>"
  /// with the last recoverable failure and CVODE's message; an exception other
  /// than SolverError from a callback is nested in it.
  [[noreturn]] void throw_failure(const std::string& cause) {
    double reached_time = std::numeric_limits<double>::quiet_NaN();
    CVodeGetCurrentTime(cvode.get(), &reached_time);
    std::string message = "integration failed at t = " + format_time(reached_time) + " s: " + cause;
    if (fatal_error) {
      try {
        std::rethrow_exception(fatal_error);
      } catch (const std::exception& error) {
        std::throw_with_nested(SolverError(message + "; the system threw: " + error.what()));
      } catch (...) {
        std::throw_with_nested(SolverError(message + "; the system threw a non-standard exception"));
      }
    }
    if (recoverable_error) {
      try {
        std::rethrow_exception(recoverable_error);
      } catch (const std::exception& error) {
        message += std::string("; last recoverable failure: ") + error.what();
      }
    }
    if (!cvode_message.empty()) message += "; " + cvode_message;
    if (!cvode_warning.empty()) message += "; warning: " + cvode_warning;
    throw SolverError(message);
  }

  // --- callbacks: no exception leaves them ------------------------------------

  /// Runs body; a SolverError becomes `recoverable`, anything else `fatal`.
  template <typename Body>
  int guarded(Body&& body, int recoverable, int fatal) noexcept {
    try {
      return body();
    } catch (const SolverError&) {
      recoverable_error = std::current_exception();
      return recoverable;
    } catch (...) {
      fatal_error = std::current_exception();
      return fatal;
    }
  }

  // y' = [v; M^-1 f(t, u, v)]
  int evaluate_rhs(double t, N_Vector y, N_Vector y_dot) {
    MYOFEM_PROFILE_SCOPE("solve.rhs");
    const auto state_view = serial_view(y);
    auto derivative = serial_view(y_dot);
    displacement = state_view.head(size);
    velocity = state_view.tail(size);
    system.force(t, displacement, velocity, force);
    {
      MYOFEM_PROFILE_SCOPE("solve.mass_solve");
      mass_solver.solve_in_place(force, acceleration);
    }
    if (!acceleration.allFinite())
      throw SolverError("the force is not finite (NaN or Inf) at t = " + format_time(t) + " s");
    derivative.head(size) = velocity;
    derivative.tail(size) = acceleration;
    return 0;
  }

  int newton_solve(N_Vector x, N_Vector b) {
    void* memory = cvode.get();
    double gamma = 0.0;
    check_sundials(CVodeGetCurrentGamma(memory, &gamma), "CVodeGetCurrentGamma");
    newton->update(memory, gamma);
    const auto rhs = serial_view(b);
    auto solution = serial_view(x);
    newton->solve(rhs, gamma, solution);
    return SUNLS_SUCCESS;
  }

  static Impl& from(void* data) { return *static_cast<Impl*>(data); }

  // dense_tangents: J = [[0, I], [-M^-1 K, -M^-1 D]] from the system's tangents
  static int jacobian_callback(realtype t, N_Vector y, N_Vector, SUNMatrix jacobian, void* user_data, N_Vector,
                               N_Vector, N_Vector) {
    Impl& impl = from(user_data);
    return impl.guarded(
        [&] {
          MYOFEM_PROFILE_SCOPE("solve.jacobian");
          impl.dense_jacobian->evaluate(t, serial_view(y), impl.mass_solver, SM_CONTENT_D(jacobian)->data);
          return 0;
        },
        1, -1);
  }

  static int rhs_callback(realtype t, N_Vector y, N_Vector y_dot, void* user_data) {
    Impl& impl = from(user_data);
    return impl.guarded([&] { return impl.evaluate_rhs(t, y, y_dot); }, 1, -1);
  }

  static void error_callback(int error_code, const char* module, const char* function, char* message,
                             void* user_data) {
    try {
      Impl& impl = from(user_data);
      const std::string text = std::string(module) + " (" + function + "): " + message;
      if (error_code == CV_WARNING)
        impl.cvode_warning = text;
      else
        impl.cvode_message = text;
    } catch (...) {
      // the message is lost; the return flag still reports the failure
    }
  }

  static SUNLinearSolver_Type gettype_op(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }
  static SUNLinearSolver_ID getid_op(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
  static int initialize_op(SUNLinearSolver solver) {
    from(solver->content).newton->restart();
    return SUNLS_SUCCESS;
  }
  static int setup_op(SUNLinearSolver solver, SUNMatrix) {
    // CVODE 6.4 never calls this for a matrix-embedded solver; honour it anyway
    from(solver->content).newton->request_setup();
    return SUNLS_SUCCESS;
  }
  static int solve_op(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, realtype) {
    Impl& impl = from(solver->content);
    impl.last_linear_flag = impl.guarded([&] { return impl.newton_solve(x, b); }, SUNLS_PACKAGE_FAIL_REC,
                                         SUNLS_PACKAGE_FAIL_UNREC);
    return impl.last_linear_flag;
  }
  // direct variant: A = I - gamma J is "formed" (factorised) when CVODE asks
  int setup_linear_system(double t, N_Vector y, booleantype jacobian_ok, booleantype* jacobian_current,
                          double gamma) {
    *jacobian_current = SUNFALSE;
    if (!jacobian_ok) {
      newton->evaluate_tangents(t, serial_view(y));
      *jacobian_current = SUNTRUE;
    }
    newton->factorize(gamma);
    return 0;
  }

  static int linsys_callback(realtype t, N_Vector y, N_Vector, SUNMatrix, booleantype jacobian_ok,
                             booleantype* jacobian_current, realtype gamma, void* user_data, N_Vector, N_Vector,
                             N_Vector) {
    Impl& impl = from(user_data);
    return impl.guarded([&] { return impl.setup_linear_system(t, y, jacobian_ok, jacobian_current, gamma); }, 1,
                        -1);
  }
  static SUNLinearSolver_Type gettype_direct_op(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
  static int setup_direct_op(SUNLinearSolver, SUNMatrix) { return SUNLS_SUCCESS; }  // done in linsys_callback
  static int solve_direct_op(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, realtype) {
    Impl& impl = from(solver->content);
    impl.last_linear_flag = impl.guarded(
        [&] {
          const auto rhs = serial_view(b);
          auto solution = serial_view(x);
          // CVODE itself scales for a changed gamma here
          impl.newton->solve(rhs, impl.newton->factorized_gamma(), solution);
          return SUNLS_SUCCESS;
        },
        SUNLS_PACKAGE_FAIL_REC, SUNLS_PACKAGE_FAIL_UNREC);
    return impl.last_linear_flag;
  }
  // klu: A = diag(I, M) (I - gamma J) is filled here, KLU factorises it in setup_klu_op
  int setup_klu_system(double t, N_Vector y, booleantype jacobian_ok, booleantype* jacobian_current, double gamma,
                       SUNMatrix matrix) {
    *jacobian_current = SUNFALSE;
    if (!jacobian_ok || !first_order_matrix->has_tangents()) {
      first_order_matrix->evaluate_tangents(system, t, serial_view(y));
      ++klu_tangent_evaluations;
      *jacobian_current = SUNTRUE;
    }
    first_order_matrix->write_values(gamma, SM_DATA_S(matrix));
    ++klu_setups;
    return 0;
  }
  static int klu_linsys_callback(realtype t, N_Vector y, N_Vector, SUNMatrix matrix, booleantype jacobian_ok,
                                 booleantype* jacobian_current, realtype gamma, void* user_data, N_Vector, N_Vector,
                                 N_Vector) {
    Impl& impl = from(user_data);
    return impl.guarded(
        [&] { return impl.setup_klu_system(t, y, jacobian_ok, jacobian_current, gamma, matrix); }, 1, -1);
  }
  static int initialize_klu_op(SUNLinearSolver solver) {
    return SUNLinSolInitialize(from(solver->content).klu_solver.get());
  }
  static int setup_klu_op(SUNLinearSolver solver, SUNMatrix matrix) {
    Impl& impl = from(solver->content);
    impl.last_linear_flag = SUNLinSolSetup(impl.klu_solver.get(), matrix);
    return impl.last_linear_flag;
  }
  static int solve_klu_op(SUNLinearSolver solver, SUNMatrix matrix, N_Vector x, N_Vector b, realtype tolerance) {
    Impl& impl = from(solver->content);
    // CVODE scales the solution for a changed gamma itself (a direct solver)
    impl.first_order_matrix->scale_rhs(serial_view(b), serial_view(impl.klu_rhs.get()));
    impl.last_linear_flag = SUNLinSolSolve(impl.klu_solver.get(), matrix, x, impl.klu_rhs.get(), tolerance);
    return impl.last_linear_flag;
  }

  static SUNMatrix_ID matrix_getid_op(SUNMatrix) { return SUNMATRIX_CUSTOM; }
  static void matrix_destroy_op(SUNMatrix matrix) { SUNMatFreeEmpty(matrix); }

  static sunindextype lastflag_op(SUNLinearSolver solver) { return from(solver->content).last_linear_flag; }
  static int free_op(SUNLinearSolver solver) {
    if (solver == nullptr) return SUNLS_SUCCESS;
    solver->content = nullptr;  // the Impl is not owned by the solver
    SUNLinSolFreeEmpty(solver);
    return SUNLS_SUCCESS;
  }

  // --- data -------------------------------------------------------------------

  const SecondOrderSystem& system;
  IntegratorOptions options;
  int size;
  SparseCholesky mass_solver;
  std::optional<ReducedNewtonSolver> newton;  // bdf + reduced only
  std::optional<FirstOrderNewtonMatrix> first_order_matrix;  // bdf + klu only
  std::optional<DenseFirstOrderJacobian> dense_jacobian;      // bdf + dense_tangents only
  long klu_setups = 0;               // klu: matrix fills + KLU factorisations, across restarts
  long klu_tangent_evaluations = 0;  // klu: tangents() calls

  // scratch for the RHS, n each
  Eigen::VectorXd force, displacement, velocity, acceleration;

  double start_time = 0.0;
  double last_output_time = 0.0;
  std::optional<double> stop_time;  // the caller's stop time until the steps reach it
  double cvode_stop_time = 0.0;     // CVODE's, active while cvode_stop_pending
  bool cvode_stop_pending = false;
  IntegratorStats accumulated;  // CVODE's counters before the last restart

  std::exception_ptr recoverable_error;  // last SolverError from a callback
  std::exception_ptr fatal_error;        // any other exception from a callback
  std::string cvode_message;             // CVODE's last error message
  std::string cvode_warning;             // CVODE's last warning
  int last_linear_flag = SUNLS_SUCCESS;

  // SUNDIALS objects: the context first and CVODE memory last, so that CVODE
  // is freed first and the context last
  SunContext context;
  SunVector state;   // initial state handed to CVodeInit / CVodeReInit
  SunVector output;  // dense output
  SunMatrix dense_matrix;
  SunMatrix placeholder_matrix;  // reduced: no data, only its identity
  SunMatrix sparse_matrix;       // klu: the 2n x 2n CSC Newton matrix
  SunVector klu_rhs;             // klu: the scaled right-hand side
  SunLinearSolver klu_solver;    // klu: SUNLinSol_KLU, wrapped by linear_solver
  SunLinearSolver linear_solver;
  SunNonlinearSolver nonlinear_solver;
  CvodeMemory cvode;
};

void record_in_profile(const IntegratorStats& stats) {
  profile::add_count("cvode.steps", stats.steps);
  profile::add_count("cvode.rhs_evals", stats.rhs_evals);
  profile::add_count("cvode.linear_setups", stats.linear_setups);
  profile::add_count("cvode.factorizations", stats.factorizations);
  profile::add_count("cvode.jacobian_evals", stats.jacobian_evals);
  profile::add_count("cvode.newton_iters", stats.newton_iters);
  profile::add_count("cvode.newton_conv_fails", stats.newton_conv_fails);
  profile::add_count("cvode.error_test_fails", stats.error_test_fails);
  if (stats.stability_order_reductions > 0)
    profile::add_count("cvode.stability_order_reductions", stats.stability_order_reductions);
}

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
    if (impl.newton) impl.newton->reset_counters();
    impl.klu_setups = impl.klu_tangent_evaluations = 0;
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
