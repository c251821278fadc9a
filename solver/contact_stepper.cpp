#include "contact_stepper.hpp"

#include <algorithm>
#include <cmath>

namespace drft::detail {

int DiscOde::rhs(double /*t*/, const double* y, double* ydot) {
  ++rhs_count;
  const ScaledState s = from_ode(y);
  const Resultant f = model_.resultant(s);
  ydot[0] = s.vx;
  ydot[1] = s.vz;
  ydot[2] = s.omega;
  ydot[3] = f.fx;
  ydot[4] = 1.0 + f.fz;  // gravity along +z (down), scaled to 1
  ydot[5] = model_.medium().inv_inertia * f.torque;
  return 0;
}

int DiscOde::jacobian(double /*t*/, const double* y, double* jac) {
  // y = (x, z + 1, phi, vx, vz, omega); column-major, jac[i + 6 j] = d ydot_i / d y_j.
  const ResultantJacobian f = model_.jacobian(from_ode(y));
  for (int k = 0; k < kStateSize * kStateSize; ++k) jac[k] = 0.0;
  jac[0 + 6 * 3] = 1.0;  // x' = vx
  jac[1 + 6 * 4] = 1.0;  // z' = vz
  jac[2 + 6 * 5] = 1.0;  // phi' = omega
  const double row_scale[3] = {1.0, 1.0, model_.medium().inv_inertia};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 5; ++j) jac[(3 + i) + 6 * (1 + j)] = row_scale[i] * f.d[i][j];
  }
  return 0;
}

void DiscOde::roots(double /*t*/, const double* y, double* g) {
  contact_event_values(from_ode(y), rest_, g);
}

namespace {

std::vector<int> event_directions() {
  std::vector<int> d;
  for (const auto& e : kContactEvents) d.push_back(static_cast<int>(e.direction));
  return d;
}

// --- CVODE ------------------------------------------------------------------
class CvodeStepper : public ContactStepper {
 public:
  CvodeStepper(DiscOde& ode, const SolverOptions& opt)
      : ode_(ode), cvode_(ode, kStateSize, kContactEventCount, options(opt)) {}

  void begin_impact() override { cvode_.restart_step_budget(); }

  void start(double t0, const ScaledState& s) override {
    const auto y = to_ode(s);
    cvode_.reset(t0, y.data());
    cvode_.set_root_directions(event_directions());
    set_last(t0, s);
  }

  StepReport advance(double tout) override {
    StepReport r;
    double y[kStateSize];
    const AdvanceResult a = cvode_.advance(tout, y);
    r.t = a.t;
    r.state = from_ode(y);
    if (a.status == AdvanceStatus::Failure) {
      r.status = StepStatus::Failure;
      r.message = a.message;
    } else if (a.status == AdvanceStatus::Root) {
      r.status = StepStatus::Event;
      for (int i = 0; i < kContactEventCount; ++i) r.fired[i] = a.roots[i];
    }
    return r;
  }

  bool observes_steps() const override { return true; }

  // CV_ONE_STEP calls toward tout. CV_NORMAL toward a tout beyond the events searches each step for
  // roots over the whole step, as CV_ONE_STEP does, so both find the same events; a root past tout
  // (which CV_NORMAL would not search for) ends the call at tout.
  StepReport advance_observed(double tout, const StepObserver& seen) override {
    StepReport r;
    double y[kStateSize];
    double t_lo = t_;
    while (true) {
      const AdvanceResult a = cvode_.advance_one_step(tout, y);
      if (a.status == AdvanceStatus::Failure) {
        r.status = StepStatus::Failure;
        r.message = a.message;
        r.t = t_;  // the state at the last step, as CV_NORMAL returns it
        r.state = from_ode(y_last_.data());
        return r;
      }
      if (a.t >= tout) {
        if (tout > t_lo) seen(t_lo, tout);
        r.t = tout;
        r.state = interpolate(tout);
        set_last(tout, r.state);
        return r;
      }
      seen(t_lo, a.t);
      set_last(a.t, from_ode(y));
      t_lo = a.t;
      if (a.status == AdvanceStatus::Root) {
        r.status = StepStatus::Event;
        for (int i = 0; i < kContactEventCount; ++i) r.fired[i] = a.roots[i];
        r.t = a.t;
        r.state = from_ode(y);
        return r;
      }
    }
  }

  ScaledState interpolate(double t) const override {
    double y[kStateSize];
    cvode_.interpolate(t, y);
    return from_ode(y);
  }

  StepperCounts counts() const override {
    const CvodeStats s = cvode_.stats();
    StepperCounts c;
    c.steps = s.steps;
    c.rhs_evals = s.rhs_evals + s.lin_rhs_evals;
    c.root_evals = s.root_evals;
    c.jac_evals = s.jac_evals;
    c.reinits = s.reinits;
    c.error_test_fails = s.error_test_fails;
    c.nonlinear_fails = s.nonlinear_fails;
    c.lin_setups = s.lin_setups;
    c.nonlin_iters = s.nonlin_iters;
    return c;
  }

 private:
  void set_last(double t, const ScaledState& s) {
    t_ = t;
    y_last_ = to_ode(s);
  }
  double t_ = 0;                              // last state returned (observed stepping)
  std::array<double, kStateSize> y_last_{};
  static CvodeOptions options(const SolverOptions& o) {
    CvodeOptions c;
    c.bdf = o.method != SolverMethod::Adams;
    c.rtol = o.rtol;
    c.atol = o.atol_scaled;
    const double atol_v = o.atol_scaled * o.velocity_atol_factor;
    c.atol_components = {o.atol_scaled, o.atol_scaled, o.atol_scaled, atol_v, atol_v, atol_v};  // x, z+1, phi | vx, vz, omega
    c.max_steps = o.max_steps;
    c.max_step = o.max_step_scaled;
    c.initial_step = o.initial_step_scaled;
    c.analytic_jacobian = o.analytic_jacobian;
    c.tuning = o.cvode;
    return c;
  }
  DiscOde& ode_;
  CvodeIntegrator cvode_;
};

// --- Fixed-step classical RK4 (the seed paper's method) ----------------------
class Rk4Stepper : public ContactStepper {
 public:
  Rk4Stepper(DiscOde& ode, const SolverOptions& opt) : ode_(ode), dt_(opt.dt_scaled), max_steps_(opt.max_steps) {}

  void begin_impact() override { budget_base_ = counts_.steps; }

  void start(double t0, const ScaledState& s) override {
    t_ = t0;
    y_ = to_ode(s);
    just_fired_ = -1;
    ++counts_.reinits;
  }

  StepReport advance(double tout) override {
    StepReport r;
    double g0[kContactEventCount], g1[kContactEventCount];
    ode_.roots(t_, y_.data(), g0);
    // Fixed steps regardless of tout (output never changes the step sequence);
    // returns at the first step end at or after tout.
    while (t_ < tout) {
      const double h = dt_;
      if (!(t_ + h > t_)) return failure(r, "clock: t + dt_scaled == t (step below the resolution of t)");
      if (counts_.steps - budget_base_ >= max_steps_) {
        return failure(r, "step limit reached (" + std::to_string(max_steps_) + " steps)");
      }
      std::array<double, kStateSize> y1;
      if (!step(y_.data(), h, y1.data())) return failure(r, rhs_message_);
      ode_.roots(t_ + h, y1.data(), g1);
      // Earliest crossing in this step, located by linear interpolation of g.
      int first = -1;
      double frac = 2.0;
      for (int i = 0; i < kContactEventCount; ++i) {
        if (!crosses(g0[i], g1[i], kContactEvents[i].direction)) continue;
        if (i == just_fired_ && std::fabs(g0[i]) < 1e-8) continue;  // the root we stopped on
        const double f = g0[i] / (g0[i] - g1[i]);
        if (f < frac) { frac = f; first = i; }
      }
      if (first >= 0) {
        const double hf = h * std::clamp(frac, 0.0, 1.0);
        if (!step(y_.data(), hf, y1.data())) return failure(r, rhs_message_);
        t_ += hf;
        y_ = y1;
        r.status = StepStatus::Event;
        r.fired[first] = g1[first] > g0[first] ? 1 : -1;
        just_fired_ = first;
        r.t = t_;
        r.state = from_ode(y_.data());
        return r;
      }
      t_ += h;
      y_ = y1;
      just_fired_ = -1;
      std::copy(g1, g1 + kContactEventCount, g0);
    }
    r.t = t_;
    r.state = from_ode(y_.data());
    return r;
  }

  StepperCounts counts() const override {
    StepperCounts c = counts_;
    c.rhs_evals = rhs_evals_;
    return c;
  }

 private:
  // The state at the current time stays where it was on a failure.
  StepReport& failure(StepReport& r, const std::string& message) const {
    r.status = StepStatus::Failure;
    r.message = message;
    r.t = t_;
    r.state = from_ode(y_.data());
    return r;
  }

  // One RHS evaluation; false (and rhs_message_) on a non-zero return code or a non-finite value
  // (a fixed step cannot retry smaller, unlike CVODE).
  bool eval(double t, const double* y, double* ydot) {
    ++rhs_evals_;
    const int rc = ode_.rhs(t, y, ydot);
    if (rc != 0) {
      rhs_message_ = "fixed_rk4: right-hand side returned " + std::to_string(rc) + " at t = " + std::to_string(t);
      return false;
    }
    for (int i = 0; i < kStateSize; ++i) {
      if (!std::isfinite(ydot[i])) {
        rhs_message_ = "fixed_rk4: non-finite right-hand side at t = " + std::to_string(t);
        return false;
      }
    }
    return true;
  }

  bool step(const double* y, double h, double* out) {
    double k1[kStateSize], k2[kStateSize], k3[kStateSize], k4[kStateSize], tmp[kStateSize];
    ++counts_.steps;
    if (!eval(t_, y, k1)) return false;
    for (int i = 0; i < kStateSize; ++i) tmp[i] = y[i] + 0.5 * h * k1[i];
    if (!eval(t_ + 0.5 * h, tmp, k2)) return false;
    for (int i = 0; i < kStateSize; ++i) tmp[i] = y[i] + 0.5 * h * k2[i];
    if (!eval(t_ + 0.5 * h, tmp, k3)) return false;
    for (int i = 0; i < kStateSize; ++i) tmp[i] = y[i] + h * k3[i];
    if (!eval(t_ + h, tmp, k4)) return false;
    for (int i = 0; i < kStateSize; ++i) out[i] = y[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    return true;
  }

  DiscOde& ode_;
  double dt_;
  long max_steps_;
  long budget_base_ = 0;     // steps when the current impact began
  std::string rhs_message_;  // why the last step failed
  int just_fired_ = -1;  // event located at the end of the previous advance
  double t_ = 0;
  std::array<double, kStateSize> y_{};
  StepperCounts counts_;
  long rhs_evals_ = 0;
};

}  // namespace

std::unique_ptr<ContactStepper> make_cvode_stepper(DiscOde& ode, const SolverOptions& opt) {
  return std::make_unique<CvodeStepper>(ode, opt);
}
std::unique_ptr<ContactStepper> make_rk4_stepper(DiscOde& ode, const SolverOptions& opt) {
  return std::make_unique<Rk4Stepper>(ode, opt);
}

}  // namespace drft::detail
