// Private: integrators of the contact phase (CVODE adaptive, or fixed-step RK4),
// behind one interface so the impact logic and the events are shared.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "drft/solver/cvode_integrator.hpp"
#include "drft/solver/events.hpp"
#include "drft/solver/force_model.hpp"
#include "drft/solver/impact.hpp"

namespace drft::detail {

// ODE variables: the scaled state with the lowest-point DEPTH z + 1 in place of the centre
// depth z, so that relative tolerances act on the depth itself (which starts at 0 at entry).
inline std::array<double, kStateSize> to_ode(const ScaledState& s) {
  return {s.x, s.z + 1.0, s.phi, s.vx, s.vz, s.omega};
}
inline ScaledState from_ode(const double* y) { return {y[0], y[1] - 1.0, y[2], y[3], y[4], y[5]}; }

// The scaled equations of motion (design §2.4) as an ODE with the contact events.
class DiscOde : public OdeSystem {
 public:
  DiscOde(const DrftForceModel& model, double rest_speed_scaled) : model_(model), rest_(rest_speed_scaled) {}
  int rhs(double t, const double* y, double* ydot) override;
  void roots(double t, const double* y, double* g) override;
  bool has_jacobian() const override { return true; }
  int jacobian(double t, const double* y, double* jac) override;
  long rhs_count = 0;  // evaluations made through rhs()

 private:
  const DrftForceModel& model_;
  double rest_;
};

enum class StepStatus { Reached, Event, Failure };

struct StepReport {
  StepStatus status = StepStatus::Reached;
  double t = 0;
  ScaledState state;
  std::array<int, kContactEventCount> fired{};  // +1 / -1 per event that fired (direction), 0 otherwise
  std::string message;                          // on Failure
};

struct StepperCounts {
  long steps = 0, rhs_evals = 0, root_evals = 0, jac_evals = 0, reinits = 0, error_test_fails = 0,
       nonlinear_fails = 0, lin_setups = 0, nonlin_iters = 0;
};

// Told, after each internal step, the interval (t0, t1] it covered (samples between steps).
using StepObserver = std::function<void(double t0, double t1)>;

class ContactStepper {
 public:
  virtual ~ContactStepper() = default;
  virtual void begin_impact() = 0;                          // a new impact: restart the step budget
  virtual void start(double t0, const ScaledState& s) = 0;  // begin a contact phase (re-initialise)
  virtual StepReport advance(double tout) = 0;             // toward tout; stops at events
  // As advance(tout), taking the same steps and stopping at the same events, but reporting each
  // step to `seen`, after which interpolate() gives the state anywhere inside it. False when
  // the stepper has no such mode (then sample through the returns of advance()).
  virtual bool observes_steps() const { return false; }
  virtual StepReport advance_observed(double tout, const StepObserver& seen) { (void)seen; return advance(tout); }
  virtual ScaledState interpolate(double t) const { (void)t; return {}; }
  virtual StepperCounts counts() const = 0;                 // cumulative since construction
};

std::unique_ptr<ContactStepper> make_cvode_stepper(DiscOde& ode, const SolverOptions& opt);
std::unique_ptr<ContactStepper> make_rk4_stepper(DiscOde& ode, const SolverOptions& opt);

}  // namespace drft::detail
