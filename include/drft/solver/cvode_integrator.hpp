// RAII wrapper over SUNDIALS CVODE (6.x and 7.x): owns every SUNDIALS object,
// translates return codes, never lets a C++ exception cross CVODE's C frames.
#pragma once

#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace drft {

// The ODE y' = f(t, y) with root functions g(t, y).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  // Return 0 on success, > 0 for a recoverable failure (CVODE retries with a smaller step).
  virtual int rhs(double t, const double* y, double* ydot) = 0;
  virtual void roots(double t, const double* y, double* g) = 0;
  // The Jacobian df/dy at (t, y), column-major n x n into jac (jac[i + n j] = df_i/dy_j); the same
  // return codes as rhs. Only called when has_jacobian() (else CVODE gets a difference quotient).
  virtual bool has_jacobian() const { return false; }
  virtual int jacobian(double /*t*/, const double* /*y*/, double* /*jac*/) { return -1; }
};

// CVODE's step-size, order and Newton settings (docs/benchmarks.md, "CVODE settings": chosen on
// the default grid). Defaults are CVODE's own unless noted there.
struct CvodeTuning {
  int max_order = 5;               // BDF order limit (CVodeSetMaxOrd)
  long lsetup_frequency = 20;      // steps between linear-solver setups (msbp)
  long jac_eval_frequency = 51;    // steps between Jacobian evaluations (msbj)
  double dgmax_lsetup = 0.3;       // relative change of gamma that forces a setup
  int max_nonlin_iters = 3;        // Newton iterations per step attempt
  double nonlin_conv_coef = 0.3;   // Newton convergence test coefficient (CVODE: 0.1; benchmarks.md)
  bool stability_limit_detection = false;  // BDF stability limit detection (orders >= 3)
  double eta_fixed_min = 0.0, eta_fixed_max = 1.5;  // keep the step when the ratio is in this range
  double eta_max = 10.0;           // largest step growth in general steps
  bool lean_vector_ops = true;     // plain-loop vector operations (lean_vector.hpp), not the library's
  bool small_dense_solver = true;  // fixed-size LU (small_dense_solver.hpp), not SUNLinSol_Dense
};

struct CvodeOptions {
  bool bdf = true;          // BDF + dense Newton (default) or Adams + fixed point
  double rtol = 1e-6;
  double atol = 1e-8;
  // Absolute tolerance per component (n values); empty: atol for every component.
  std::vector<double> atol_components;
  long max_steps = 50000;   // total internal steps before failure
  double max_step = 0.0;    // 0 = unlimited
  double initial_step = 0.0;  // first step after each reset; 0 = CVODE's own estimate
  double jacobian_scale = 1e-2;  // difference-quotient increment: sqrt(eps) * max(|y_j|, this)
  bool analytic_jacobian = true;  // the system's jacobian() when it has one, else the quotient
  CvodeTuning tuning;
};

struct CvodeStats {
  long steps = 0, rhs_evals = 0;
  long lin_rhs_evals = 0;  // RHS evaluations for difference-quotient Jacobians
  long root_evals = 0, jac_evals = 0;
  long lin_setups = 0, nonlin_iters = 0;
  long error_test_fails = 0, nonlinear_fails = 0, reinits = 0;
};

enum class AdvanceStatus { Reached, Root, Failure };

struct AdvanceResult {
  AdvanceStatus status = AdvanceStatus::Reached;
  double t = 0;
  std::vector<int> roots;  // per root function: +1 rose, -1 fell, 0 none (on Root)
  std::string message;     // CVODE flag name on Failure
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(OdeSystem& system, int n_state, int n_roots, const CvodeOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Start (or restart after a mode switch) at (t0, y0): CVodeInit once, CVodeReInit after.
  void reset(double t0, const double* y0);
  // Per-root directions: +1 rising only, -1 falling only, 0 both.
  void set_root_directions(const std::vector<int>& directions);
  // Integrate toward tout (CV_NORMAL); y receives the state at the returned t.
  AdvanceResult advance(double tout, double* y);
  // One internal step (CV_ONE_STEP; tout gives the direction): y receives the state at the
  // returned t, the step's end or a root inside it. A sequence of these takes the same steps and
  // finds the same roots as advance() toward a tout beyond them.
  AdvanceResult advance_one_step(double tout, double* y);
  // Dense output inside the last step: y(t).
  void interpolate(double t, double* y) const;
  // Start counting toward options.max_steps from now (e.g. at the start of each impact).
  void restart_step_budget();
  // Counters summed over every reset since construction.
  CvodeStats stats() const;

 private:
  AdvanceResult advance_task(double tout, double* y, int task);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace drft
