// One impact: specification, result and the solver that turns one into the other.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drft/common/outcome.hpp"
#include "drft/solver/cvode_integrator.hpp"
#include "drft/solver/force_model.hpp"
#include "drft/solver/medium.hpp"
#include "drft/solver/projectile.hpp"
#include "drft/solver/state.hpp"

namespace drft {

enum class SolverMethod { Bdf, Adams, FixedRk4 };
std::string to_string(SolverMethod m);  // "bdf", "adams", "fixed_rk4"

struct SolverOptions {
  SolverMethod method = SolverMethod::Bdf;
  double rtol = 1e-6;           // relative tolerance (adaptive methods)
  double atol_scaled = 1e-8;    // absolute tolerance on the scaled state
  // Absolute tolerance of the velocities (vx, vz, omega R, in sqrt(gR)) = this * atol_scaled; the
  // positions keep atol_scaled (docs/benchmarks.md, "tolerance per component"; not read from configs).
  double velocity_atol_factor = 100.0;
  long max_steps = 50000;       // internal steps per impact before giving up (unresolved)
  double t_max_scaled = 100.0;  // T_max / sqrt(R/g) (D13)
  double dt_scaled = 3.49e-4;   // fixed_rk4 step / sqrt(R/g) (1e-5 s on Earth at R = 8.08 mm)
  double max_step_scaled = 0.25;  // largest adaptive step, so no event is stepped over
  // First adaptive step of each contact phase. CVODE's own estimate sees zero force at
  // entry and can take a first step deep into the bed (docs/physics.md, "Integration").
  double initial_step_scaled = 1e-4;
  // BDF Newton matrix from the exact Jacobian of the force model (true) or a difference quotient.
  bool analytic_jacobian = true;
  CvodeTuning cvode;  // BDF order, setup and step-ratio settings (not read from configs)
  ForceModelOptions integration;
};

struct OutcomeOptions {
  double kappa = 0.5;                         // roll-out: final depth <= kappa * d_max
  double rollout_travel_over_radius = 2.0;    // roll-out: centre travel after d_max >= this * R
  double rest_speed_scaled = 1e-2;            // rest: |v_c| + |omega| R < this * sqrt(gR) (D12)
  double ricochet_min_apex_over_radius = 0.3; // ricochet guard: apex of the lowest point above the surface / R (D17)
};

struct LaunchSpec {
  double froude = 24.87;             // |v0| / sqrt(g R)
  double angle_rad = 0.7853981633974483;  // below the horizontal, (0, pi/2]
  double height_over_radius = 0.0;   // lowest point above the surface at t = 0, / R
  double spin_scaled = 0.0;          // omega0 * sqrt(R/g)
  int direction = +1;                // +1 launch toward +x, -1 the mirror image (toward -x, spin negated)
};

struct OutputOptions {
  bool trajectory = true;            // record samples
  double sample_every_scaled = 0.01; // sample spacing / sqrt(R/g), > 0
  double max_rows = 1e7;             // most trajectory rows t_max / sample_every may ask for
  // Sample by interpolating inside the integrator's own steps instead of stopping it at each
  // sample time, so the steps, events and results are exactly those of a solve without samples
  // (adaptive methods; a map's paths). Not a config key.
  bool sample_between_steps = false;
};

// The fixed_rk4 clock bound: t_max_scaled / dt_scaled at most this, so that t + dt > t at every
// t <= t_max with room to spare (docs/errors.md, "Bounds on derived work").
inline constexpr double kMaxFixedSteps = 1e12;

// Everything one impact needs. The solver works in scaled units; gravity and the
// projectile radius only convert inputs and outputs.
struct ImpactSpec {
  double gravity_mps2 = 9.81;
  Projectile projectile;
  Medium medium;
  LaunchSpec launch;
  SolverOptions solver;
  OutcomeOptions outcome;
  OutputOptions output;
};

struct EventRecord {
  std::string name;  // "launch", "surface_entry", "surface_exit", "max_depth", "rest", "t_max"
  double t_scaled = 0;
  ScaledState state;
};

struct SolverStats {
  long steps = 0;          // integrator steps
  long rhs_evals = 0;      // right-hand-side evaluations, including those for difference-quotient Jacobians
  long root_evals = 0;     // root-function evaluations
  long jac_evals = 0;      // Jacobian evaluations
  long reinits = 0;        // integrator (re)initialisations at mode switches
  long error_test_fails = 0;
  long nonlinear_fails = 0;
  long lin_setups = 0;     // Newton-matrix setups (BDF)
  long nonlin_iters = 0;   // Newton iterations
  double wall_seconds = 0;
};

struct TrajectorySample {
  double t_scaled = 0;
  ScaledState state;
};

struct ImpactResult {
  Outcome outcome = Outcome::Unresolved;
  std::string reason;                  // why unresolved (empty otherwise)
  double max_depth_over_radius = 0;    // largest lowest-point depth / R
  double t_max_depth_scaled = 0;
  double x_at_max_depth = 0;           // centre x / R at the largest depth
  double first_contact_time_scaled = -1;  // first surface entry (-1: never)
  double end_time_scaled = 0;
  ScaledState final_state;
  std::vector<EventRecord> events;
  SolverStats stats;
  std::vector<TrajectorySample> trajectory;
};

// Solves impacts for one medium-projectile-solver setup; reusable (one per thread).
class ImpactSolver {
 public:
  ImpactSolver(const ImpactSpec& setup);
  ~ImpactSolver();
  ImpactSolver(const ImpactSolver&) = delete;
  ImpactSolver& operator=(const ImpactSolver&) = delete;
  // Solve for this launch with the setup's medium, solver, outcome and output options.
  ImpactResult solve(const LaunchSpec& launch);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// True when an unresolved result is a failure of the run itself (solver failure, a clock or a
// sampling loop that stopped advancing), not a physical end such as t_max: exit status 3.
bool is_run_failure(const ImpactResult& r);

// Convenience: one impact.
ImpactResult run_impact(const ImpactSpec& spec);

}  // namespace drft
