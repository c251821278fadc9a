#include "drft/solver/impact.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "contact_stepper.hpp"
#include "drft/solver/outcome.hpp"
#include "flight.hpp"

namespace drft {

std::string to_string(SolverMethod m) {
  switch (m) {
    case SolverMethod::Bdf: return "bdf";
    case SolverMethod::Adams: return "adams";
    case SolverMethod::FixedRk4: return "fixed_rk4";
  }
  return "bdf";
}

struct ImpactSolver::Impl {
  ImpactSpec setup;
  DrftForceModel model;
  detail::DiscOde ode;
  std::unique_ptr<detail::ContactStepper> stepper;

  explicit Impl(const ImpactSpec& s)
      : setup(s), model(scale_medium(s.medium, s.projectile), s.solver.integration),
        ode(model, s.outcome.rest_speed_scaled),
        stepper(s.solver.method == SolverMethod::FixedRk4 ? detail::make_rk4_stepper(ode, s.solver)
                                                          : detail::make_cvode_stepper(ode, s.solver)) {}
};

namespace {

// Returns of the contact stepper in a row that leave the time unchanged before the run is
// declared stuck (an event can legitimately return at the time it started from once or twice).
constexpr int kMaxStalledReturns = 64;

const char* const kClockReason = "clock: the contact loop no longer advances the time";
const char* const kSamplingReason = "sampling: t + sample_every_scaled == t (spacing below the resolution of t)";
const char* const kRowsReason = "sampling: more than output.max_rows trajectory rows";

// Rows recorded at events (surface entry, exit, rest, ...) on top of the sample grid that
// output.max_rows bounds before the run.
constexpr double kEventRows = 1000;

// Everything one solve accumulates.
struct Run {
  const ImpactSpec& spec;
  ImpactResult result;
  double next_sample = 0;
  const char* sampling_stalled = nullptr;  // why sampling cannot go on (no advance, too many rows)

  // The next sample time; false (and sampling_stalled) when it no longer advances.
  bool advance_sample() {
    const double next = next_sample + spec.output.sample_every_scaled;
    if (!(next > next_sample)) {
      sampling_stalled = kSamplingReason;
      return false;
    }
    if (static_cast<double>(result.trajectory.size()) >= spec.output.max_rows + kEventRows) {
      sampling_stalled = kRowsReason;
      return false;
    }
    next_sample = next;
    return true;
  }

  void event(const char* name, double t, const ScaledState& s) { result.events.push_back({name, t, s}); }
  void sample(double t, const ScaledState& s) {
    if (spec.output.trajectory) result.trajectory.push_back({t, s});
  }
  void note_depth(double t, const ScaledState& s) {
    if (s.depth() > result.max_depth_over_radius) {
      result.max_depth_over_radius = s.depth();
      result.t_max_depth_scaled = t;
      result.x_at_max_depth = s.x;
    }
  }
  // Exact samples of a flight from (t0, s0) over [t0, t1).
  void sample_flight(double t0, const ScaledState& s0, double t1) {
    if (!spec.output.trajectory) return;
    for (; next_sample < t1; ) {
      if (next_sample >= t0) sample(next_sample, detail::fly(s0, next_sample - t0));
      if (!advance_sample()) return;
    }
  }
};

ScaledState launch_state(const LaunchSpec& l) {
  ScaledState s;
  // A launch toward -x (direction -1) is the exact mirror image: odd components are
  // negated, signed zeros included.
  const double dir = l.direction < 0 ? -1.0 : 1.0;
  s.x = dir * 0.0;
  s.phi = dir * 0.0;
  s.z = -1.0 - l.height_over_radius;
  s.vx = dir * l.froude * std::cos(l.angle_rad);
  s.vz = l.froude * std::sin(l.angle_rad);
  s.omega = dir * l.spin_scaled;
  return s;
}

}  // namespace

ImpactSolver::ImpactSolver(const ImpactSpec& setup) : impl_(std::make_unique<Impl>(setup)) {}
ImpactSolver::~ImpactSolver() = default;

ImpactResult ImpactSolver::solve(const LaunchSpec& launch) {
  const auto wall0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  const ImpactSpec& spec = m.setup;
  const double t_max = spec.solver.t_max_scaled;
  const detail::StepperCounts c0 = m.stepper->counts();
  m.stepper->begin_impact();

  Run run{spec, {}, 0.0};
  ImpactResult& res = run.result;
  double t = 0;
  ScaledState s = launch_state(launch);
  run.event("launch", t, s);
  bool done = false;
  int stalled_returns = 0;  // stepper returns in a row that left t unchanged
  auto stop_unresolved = [&](const char* reason, const char* event) {
    res.outcome = Outcome::Unresolved;
    res.reason = reason;
    run.event(event, t, s);
    done = true;
  };

  // The row bound of the config reader (check_trajectory_rows), kept for specs built in code: a sample
  // spacing far below the integrator's resolution gives spurious events, not a trajectory.
  if (spec.output.trajectory && !(std::floor(t_max / spec.output.sample_every_scaled) + 1.0 <= spec.output.max_rows)) {
    stop_unresolved(kRowsReason, "sampling");
  }

  while (!done) {
    // ---- exact free flight to the surface -------------------------------
    const double tf = detail::time_to_surface(s);
    if (t + tf >= t_max) {
      run.sample_flight(t, s, t_max);
      s = detail::fly(s, t_max - t);
      t = t_max;
      if (run.sampling_stalled) {
        stop_unresolved(run.sampling_stalled, "sampling");
        break;
      }
      stop_unresolved("t_max reached in free flight", "t_max");
      break;
    }
    run.sample_flight(t, s, t + tf);
    if (run.sampling_stalled) {
      stop_unresolved(run.sampling_stalled, "sampling");
      break;
    }
    s = detail::fly(s, tf);
    s.z = -1.0;  // exactly touching
    t += tf;
    if (res.first_contact_time_scaled < 0) res.first_contact_time_scaled = t;
    run.event("surface_entry", t, s);
    run.sample(t, s);

    // ---- contact phase: integrate with events ---------------------------
    m.stepper->start(t, s);
    const bool between = spec.output.trajectory && spec.output.sample_between_steps && m.stepper->observes_steps();
    const bool dense = spec.output.trajectory && !between;
    // Samples inside each integrator step (t0, t1], by the stepper's interpolant; stops when the
    // sample clock no longer advances (run.sampling_stalled, checked after the step).
    const detail::StepObserver sample_inside = [&](double t0, double t1) {
      while (run.next_sample <= t0 && run.advance_sample()) {
      }
      while (!run.sampling_stalled && run.next_sample <= t1) {
        run.sample(run.next_sample, m.stepper->interpolate(run.next_sample));
        if (!run.advance_sample()) break;
      }
    };
    while (true) {
      while (dense && run.next_sample <= t && run.advance_sample()) {
      }
      if (run.sampling_stalled) {
        stop_unresolved(run.sampling_stalled, "sampling");
        break;
      }
      const double tout = dense ? std::min(run.next_sample, t_max) : t_max;
      const detail::StepReport r = between ? m.stepper->advance_observed(tout, sample_inside) : m.stepper->advance(tout);
      stalled_returns = r.t > t ? 0 : stalled_returns + 1;
      t = r.t;
      s = r.state;
      if (stalled_returns > kMaxStalledReturns && r.status != detail::StepStatus::Failure) {
        stop_unresolved(kClockReason, "clock");
        break;
      }
      if (r.status == detail::StepStatus::Failure) {
        res.outcome = Outcome::Unresolved;
        res.reason = "solver failure: " + r.message;
        run.event("failure", t, s);
        done = true;
        break;
      }
      if (r.status == detail::StepStatus::Reached) {
        run.sample(t, s);
        if (t >= t_max) {
          res.outcome = Outcome::Unresolved;
          res.reason = "t_max reached in contact";
          run.event("t_max", t, s);
          done = true;
          break;
        }
        continue;
      }
      // Events (at most one handled per return, in table order).
      run.sample(t, s);
      if (r.fired[static_cast<int>(EventId::MaxDepth)] != 0) {
        run.event("max_depth", t, s);
        run.note_depth(t, s);
      }
      if (r.fired[static_cast<int>(EventId::Rest)] != 0) {
        run.event("rest", t, s);
        run.note_depth(t, s);
        classify_at_rest(spec.outcome, res, s);
        done = true;
        break;
      }
      if (r.fired[static_cast<int>(EventId::SurfaceExit)] != 0) {
        run.event("surface_exit", t, s);
        const double apex = 0.5 * s.vz * s.vz;  // apex height of the lowest point / R
        if (apex >= spec.outcome.ricochet_min_apex_over_radius) {
          res.outcome = Outcome::Ricochet;
          done = true;
          // Exact ballistic arc until the lowest point is back at the surface (for plots).
          const double t_land = detail::time_to_surface(s);
          run.sample_flight(t, s, std::min(t + t_land, t_max));
          if (run.sampling_stalled) stop_unresolved(run.sampling_stalled, "sampling");
        }
        break;  // guarded hop: back to free flight
      }
    }
  }

  res.end_time_scaled = t;
  res.final_state = s;
  if (res.outcome != Outcome::Ricochet && res.first_contact_time_scaled >= 0) run.note_depth(t, s);
  const detail::StepperCounts c1 = m.stepper->counts();
  res.stats.steps = c1.steps - c0.steps;
  res.stats.rhs_evals = c1.rhs_evals - c0.rhs_evals;
  res.stats.root_evals = c1.root_evals - c0.root_evals;
  res.stats.jac_evals = c1.jac_evals - c0.jac_evals;
  res.stats.reinits = c1.reinits - c0.reinits;
  res.stats.error_test_fails = c1.error_test_fails - c0.error_test_fails;
  res.stats.nonlinear_fails = c1.nonlinear_fails - c0.nonlinear_fails;
  res.stats.lin_setups = c1.lin_setups - c0.lin_setups;
  res.stats.nonlin_iters = c1.nonlin_iters - c0.nonlin_iters;
  res.stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

bool is_run_failure(const ImpactResult& r) {
  if (r.outcome != Outcome::Unresolved) return false;
  for (const char* prefix : {"solver failure", "clock", "sampling"}) {
    if (r.reason.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

ImpactResult run_impact(const ImpactSpec& spec) {
  ImpactSolver solver(spec);
  return solver.solve(spec.launch);
}

}  // namespace drft
