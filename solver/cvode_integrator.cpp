#include "drft/solver/cvode_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "cvode_compat.hpp"
#include "lean_vector.hpp"
#include "small_dense_solver.hpp"
#include "drft/common/error.hpp"

namespace drft {
namespace {

// The name of a CVODE return flag. CVodeGetReturnFlagName returns a string the caller must free.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name != nullptr ? name : "unknown flag " + std::to_string(flag);
  std::free(name);
  return out;
}

void check(int flag, const char* call) {
  if (flag < 0) throw SolverError(std::string(call) + " failed: " + flag_name(flag));
}
template <class T>
T* check_ptr(T* p, const char* call) {
  if (!p) throw SolverError(std::string(call) + " returned null");
  return p;
}

struct ContextDeleter { void operator()(SUNContext c) const { SUNContext_Free(&c); } };
struct VectorDeleter { void operator()(_generic_N_Vector* v) const { N_VDestroy(v); } };
struct MatrixDeleter { void operator()(_generic_SUNMatrix* m) const { SUNMatDestroy(m); } };
struct LinSolDeleter { void operator()(_generic_SUNLinearSolver* s) const { SUNLinSolFree(s); } };
struct NonlinSolDeleter { void operator()(_generic_SUNNonlinearSolver* s) const { SUNNonlinSolFree(s); } };
struct CvodeDeleter { void operator()(void* m) const { CVodeFree(&m); } };

void apply_bdf_tuning(void* mem, const CvodeTuning& t) {
  check(CVodeSetMaxOrd(mem, t.max_order), "CVodeSetMaxOrd");
  check(CVodeSetLSetupFrequency(mem, t.lsetup_frequency), "CVodeSetLSetupFrequency");
  check(CVodeSetJacEvalFrequency(mem, t.jac_eval_frequency), "CVodeSetJacEvalFrequency");
  check(CVodeSetDeltaGammaMaxLSetup(mem, t.dgmax_lsetup), "CVodeSetDeltaGammaMaxLSetup");
  check(CVodeSetMaxNonlinIters(mem, t.max_nonlin_iters), "CVodeSetMaxNonlinIters");
  check(CVodeSetNonlinConvCoef(mem, t.nonlin_conv_coef), "CVodeSetNonlinConvCoef");
  check(CVodeSetStabLimDet(mem, t.stability_limit_detection ? SUNTRUE : SUNFALSE), "CVodeSetStabLimDet");
  check(CVodeSetEtaFixedStepBounds(mem, t.eta_fixed_min, t.eta_fixed_max), "CVodeSetEtaFixedStepBounds");
  check(CVodeSetEtaMax(mem, t.eta_max), "CVodeSetEtaMax");
}

}  // namespace

struct CvodeIntegrator::Impl {
  static void set_tolerances(Impl& m);
  // Declaration order = construction order; destruction runs in reverse, so the
  // CVODE memory is freed first and the context last.
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx;
  std::unique_ptr<_generic_N_Vector, VectorDeleter> y;
  std::unique_ptr<_generic_N_Vector, VectorDeleter> dense;  // interpolate()'s output (made on first use)
  std::unique_ptr<_generic_SUNMatrix, MatrixDeleter> A;
  std::unique_ptr<_generic_SUNLinearSolver, LinSolDeleter> LS;
  std::unique_ptr<_generic_SUNNonlinearSolver, NonlinSolDeleter> NLS;
  std::unique_ptr<void, CvodeDeleter> mem;

  OdeSystem* system = nullptr;
  int n = 0, n_roots = 0;
  CvodeOptions opt;
  std::vector<double> atol;  // per component (opt.atol_components, or opt.atol for all)
  bool initialised = false;
  CvodeStats totals;         // counters of finished segments (before the last reset)
  long jac_rhs_evals = 0;    // RHS evaluations made by jac_cb (all segments)
  long budget_base = 0;      // total steps when the step budget was restarted
  std::exception_ptr error;  // exception thrown inside a callback

  // Every vector CVODE passes is a clone of y (serial), so the callbacks read the data pointer directly
  // (NV_DATA_S) rather than through the dispatching N_VGetArrayPointer.
  static int rhs_cb(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      const double* yy = NV_DATA_S(y);
      double* dd = NV_DATA_S(ydot);
      const int rc = self->system->rhs(t, yy, dd);
      if (rc != 0) return rc;
      for (int i = 0; i < self->n; ++i) {
        if (!std::isfinite(dd[i])) return 1;  // recoverable: CVODE retries with a smaller step
      }
      return 0;
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }
  // Dense difference-quotient Jacobian with increments signed like the component
  // (copysign), so that a mirrored state (odd components negated, signed zeros
  // included) gets exactly the mirrored Jacobian; CVODE's built-in quotient always
  // steps up, which breaks the bitwise mirror symmetry of the solution.
  static int jac_cb(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* data, N_Vector tmp1,
                    N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    try {
      const int n = self->n;
      double* yy = NV_DATA_S(y);
      const double* f0 = NV_DATA_S(fy);
      double* f1 = NV_DATA_S(tmp1);
      const double srur = std::sqrt(2.220446049250313e-16);
      for (int j = 0; j < n; ++j) {
        const double saved = yy[j];
        const double inc = std::copysign(srur * std::max(std::fabs(saved), self->opt.jacobian_scale), saved);
        yy[j] = saved + inc;
        const double h = yy[j] - saved;  // the increment actually applied
        const int rc = self->system->rhs(t, yy, f1);
        ++self->jac_rhs_evals;
        yy[j] = saved;
        if (rc != 0) return rc;
        double* col = SUNDenseMatrix_Column(J, j);
        for (int i = 0; i < n; ++i) col[i] = (f1[i] - f0[i]) / h;
      }
      return 0;
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }
  // The system's own Jacobian (analytic), copied into CVODE's dense matrix.
  static int analytic_jac_cb(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector,
                             N_Vector) {
    auto* self = static_cast<Impl*>(data);
    try {
      double* cols = SUNDenseMatrix_Data(J);  // column-major n x n
      return self->system->jacobian(t, NV_DATA_S(y), cols);
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }
  // Error weights 1 / (rtol |y_i| + atol_i) in one loop: the same operations as CVODE's own
  // (abs, scale, add, inverse), so the same weights bit for bit.
  static int ewt_cb(N_Vector y, N_Vector w, void* data) {
    const auto* self = static_cast<const Impl*>(data);
    const double* yy = NV_DATA_S(y);
    double* ww = NV_DATA_S(w);
    const double* atol = self->atol.data();
    for (int i = 0; i < self->n; ++i) {
      const double d = self->opt.rtol * std::fabs(yy[i]) + atol[i];
      if (!(d > 0.0)) return -1;
      ww[i] = 1.0 / d;
    }
    return 0;
  }
  static int root_cb(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->system->roots(t, NV_DATA_S(y), g);
      return 0;
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }

  CvodeStats current() const {
    CvodeStats s;
    if (!initialised) return s;
    long v = 0;
    CVodeGetNumSteps(mem.get(), &v); s.steps = v;
    CVodeGetNumRhsEvals(mem.get(), &v); s.rhs_evals = v;
    CVodeGetNumGEvals(mem.get(), &v); s.root_evals = v;
    CVodeGetNumErrTestFails(mem.get(), &v); s.error_test_fails = v;
    CVodeGetNumNonlinSolvConvFails(mem.get(), &v); s.nonlinear_fails = v;
    CVodeGetNumNonlinSolvIters(mem.get(), &v); s.nonlin_iters = v;
    CVodeGetNumLinSolvSetups(mem.get(), &v); s.lin_setups = v;
    if (opt.bdf) {
      CVodeGetNumLinRhsEvals(mem.get(), &v); s.lin_rhs_evals = v;
      CVodeGetNumJacEvals(mem.get(), &v); s.jac_evals = v;
    }
    return s;
  }
};

// The lean path computes the weights in ewt_cb; the library path gives CVODE the tolerances
// (scalar, or a vector when per-component tolerances are set).
void CvodeIntegrator::Impl::set_tolerances(Impl& m) {
  const bool per_component = !m.opt.atol_components.empty();
  if (per_component && static_cast<int>(m.opt.atol_components.size()) != m.n) {
    throw SolverError("atol_components: " + std::to_string(m.opt.atol_components.size()) + " values for " +
                      std::to_string(m.n) + " components");
  }
  m.atol = per_component ? m.opt.atol_components : std::vector<double>(static_cast<std::size_t>(m.n), m.opt.atol);
  void* mem = m.mem.get();
  if (m.opt.tuning.lean_vector_ops) {
    check(CVodeWFtolerances(mem, &Impl::ewt_cb), "CVodeWFtolerances");
  } else if (per_component) {
    std::unique_ptr<_generic_N_Vector, VectorDeleter> v(check_ptr(N_VClone(m.y.get()), "N_VClone"));
    double* vv = NV_DATA_S(v.get());
    for (int i = 0; i < m.n; ++i) vv[i] = m.atol[static_cast<std::size_t>(i)];
    check(CVodeSVtolerances(mem, m.opt.rtol, v.get()), "CVodeSVtolerances");  // CVODE keeps a copy
  } else {
    check(CVodeSStolerances(mem, m.opt.rtol, m.opt.atol), "CVodeSStolerances");
  }
}

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, int n_state, int n_roots, const CvodeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.system = &system;
  m.n = n_state;
  m.n_roots = n_roots;
  m.opt = options;
  SUNContext ctx = nullptr;
  check(cvode_compat::create_context(&ctx), "SUNContext_Create");
  m.ctx.reset(ctx);
  m.y.reset(check_ptr(N_VNew_Serial(n_state, ctx), "N_VNew_Serial"));
  // Fused vector operations: CVODE's Nordsieck updates become one loop instead of a chain of
  // N_VLinearSum calls, which dominates the cost for a 6-component state.
  check(N_VEnableFusedOps_Serial(m.y.get(), SUNTRUE), "N_VEnableFusedOps_Serial");
  if (options.tuning.lean_vector_ops) detail::use_lean_ops(m.y.get());
  N_VConst(0.0, m.y.get());
  m.mem.reset(check_ptr(CVodeCreate(options.bdf ? CV_BDF : CV_ADAMS, ctx), "CVodeCreate"));
  cvode_compat::silence_errors(m.mem.get(), ctx);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reset(double t0, const double* y0) {
  Impl& m = *impl_;
  double* y = NV_DATA_S(m.y.get());
  for (int i = 0; i < m.n; ++i) y[i] = y0[i];
  void* mem = m.mem.get();
  if (!m.initialised) {
    check(CVodeInit(mem, &Impl::rhs_cb, t0, m.y.get()), "CVodeInit");
    check(CVodeSetUserData(mem, &m), "CVodeSetUserData");
    Impl::set_tolerances(m);
    if (m.n_roots > 0) check(CVodeRootInit(mem, m.n_roots, &Impl::root_cb), "CVodeRootInit");
    check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
    if (m.opt.max_step > 0) check(CVodeSetMaxStep(mem, m.opt.max_step), "CVodeSetMaxStep");
    if (m.opt.initial_step > 0) check(CVodeSetInitStep(mem, m.opt.initial_step), "CVodeSetInitStep");
    if (m.opt.bdf) {
      m.A.reset(check_ptr(SUNDenseMatrix(m.n, m.n, m.ctx.get()), "SUNDenseMatrix"));
      if (m.opt.tuning.small_dense_solver) detail::use_lean_matrix_ops(m.A.get());
      m.LS.reset(m.opt.tuning.small_dense_solver
                     ? check_ptr(detail::make_small_dense_solver(m.n, m.ctx.get()), "make_small_dense_solver")
                     : check_ptr(SUNLinSol_Dense(m.y.get(), m.A.get(), m.ctx.get()), "SUNLinSol_Dense"));
      check(CVodeSetLinearSolver(mem, m.LS.get(), m.A.get()), "CVodeSetLinearSolver");
      const bool analytic = m.opt.analytic_jacobian && m.system->has_jacobian();
      check(CVodeSetJacFn(mem, analytic ? &Impl::analytic_jac_cb : &Impl::jac_cb), "CVodeSetJacFn");
      apply_bdf_tuning(mem, m.opt.tuning);
    } else {
      m.NLS.reset(check_ptr(SUNNonlinSol_FixedPoint(m.y.get(), 0, m.ctx.get()), "SUNNonlinSol_FixedPoint"));
      check(CVodeSetNonlinearSolver(mem, m.NLS.get()), "CVodeSetNonlinearSolver");
    }
    m.initialised = true;
  } else {
    const CvodeStats c = m.current();
    m.totals.steps += c.steps;
    m.totals.rhs_evals += c.rhs_evals;
    m.totals.lin_rhs_evals += c.lin_rhs_evals;
    m.totals.root_evals += c.root_evals;
    m.totals.jac_evals += c.jac_evals;
    m.totals.error_test_fails += c.error_test_fails;
    m.totals.nonlinear_fails += c.nonlinear_fails;
    m.totals.lin_setups += c.lin_setups;
    m.totals.nonlin_iters += c.nonlin_iters;
    check(CVodeReInit(mem, t0, m.y.get()), "CVodeReInit");
  }
  m.totals.reinits += 1;
}

void CvodeIntegrator::set_root_directions(const std::vector<int>& directions) {
  std::vector<int> d = directions;
  check(CVodeSetRootDirection(impl_->mem.get(), d.data()), "CVodeSetRootDirection");
}

AdvanceResult CvodeIntegrator::advance(double tout, double* y) { return advance_task(tout, y, CV_NORMAL); }

AdvanceResult CvodeIntegrator::advance_one_step(double tout, double* y) { return advance_task(tout, y, CV_ONE_STEP); }

AdvanceResult CvodeIntegrator::advance_task(double tout, double* y, int task) {
  Impl& m = *impl_;
  AdvanceResult r;
  const long used = m.totals.steps + m.current().steps - m.budget_base;
  const long left = m.opt.max_steps - used;
  if (left <= 0) {
    r.status = AdvanceStatus::Failure;
    r.message = "step limit reached (" + std::to_string(m.opt.max_steps) + " steps)";
    return r;
  }
  check(CVodeSetMaxNumSteps(m.mem.get(), left), "CVodeSetMaxNumSteps");
  sunrealtype t = 0;
  const int flag = CVode(m.mem.get(), tout, m.y.get(), &t, task);
  if (m.error) {
    auto e = m.error;
    m.error = nullptr;
    std::rethrow_exception(e);
  }
  const double* yy = NV_DATA_S(m.y.get());
  for (int i = 0; i < m.n; ++i) y[i] = yy[i];
  r.t = t;
  if (flag == CV_ROOT_RETURN) {
    r.status = AdvanceStatus::Root;
    r.roots.assign(m.n_roots, 0);
    check(CVodeGetRootInfo(m.mem.get(), r.roots.data()), "CVodeGetRootInfo");
  } else if (flag < 0) {
    r.status = AdvanceStatus::Failure;
    r.message = flag == CV_TOO_MUCH_WORK ? "step limit reached (" + std::to_string(m.opt.max_steps) + " steps)"
                                         : "CVode: " + flag_name(flag);
  }
  return r;
}

void CvodeIntegrator::interpolate(double t, double* y) const {
  if (!impl_->dense) impl_->dense.reset(check_ptr(N_VClone(impl_->y.get()), "N_VClone"));
  N_Vector v = impl_->dense.get();
  check(CVodeGetDky(impl_->mem.get(), t, 0, v), "CVodeGetDky");
  const double* vv = NV_DATA_S(v);
  for (int i = 0; i < impl_->n; ++i) y[i] = vv[i];
}

void CvodeIntegrator::restart_step_budget() { impl_->budget_base = impl_->totals.steps + impl_->current().steps; }

CvodeStats CvodeIntegrator::stats() const {
  CvodeStats s = impl_->totals;
  s.lin_rhs_evals += impl_->jac_rhs_evals;
  const CvodeStats c = impl_->current();
  s.steps += c.steps;
  s.rhs_evals += c.rhs_evals;
  s.lin_rhs_evals += c.lin_rhs_evals;
  s.root_evals += c.root_evals;
  s.jac_evals += c.jac_evals;
  s.error_test_fails += c.error_test_fails;
  s.nonlinear_fails += c.nonlinear_fails;
  s.lin_setups += c.lin_setups;
  s.nonlin_iters += c.nonlin_iters;
  return s;
}

}  // namespace drft
