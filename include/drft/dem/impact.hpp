// A projectile disc launched into a settled bed and classified by the outcome rules for
// grains (impact_outcome.hpp: docs/physics.md D11, D17), depth measured from the bed's initial
// surface z = 0 (z is depth, positive down).
//
// Launch: the nominal state (lowest point h R above the bed's mean surface at launch x, velocity v0
// at the launch angle) is the state at t = 0; the run starts earlier on the same free-flight parabola
// where the disc touches no grain (grains stand above the mean surface), and times count from t = 0.
//
// Preconditions (checked before the run, ConfigError naming the key): the launch point lies
// inside the bed, its centre more than R + 2 grain diameters from each side wall (the bed_edge
// margin), above the surface; a given time step is at most t_c / 5 unless allow_coarse_dt.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "drft/common/outcome.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/impact_outcome.hpp"
#include "drft/dem/simulation.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {


struct ProjectileSpec {
  double radius_m = 8.08e-3;
  double density_kgpm3 = 2500.0;   // mass from the bed's mass model (disc or sphere)
  double inertia_factor = 0.5;     // I = k m R^2 (D8)
};

struct ImpactLaunch {
  std::optional<double> froude;       // |v0| / sqrt(g R); exactly one of froude / speed
  std::optional<double> speed_mps;
  double angle_rad = 0.7853981633974483;  // below the horizontal
  double height_over_radius = 0.0;    // gap between lowest point and surface at t = 0, / R
  std::optional<double> x_m;          // launch x of the centre; default left wall + 0.2 width
  double spin_radps = 0.0;
};

struct ImpactSpec {
  ProjectileSpec projectile;
  ImpactLaunch launch;
  ImpactOutcomeOptions outcome;
  double dt_s = 0.0;                  // <= 0: t_c / steps_per_contact at the launch speed
  double steps_per_contact = 30.0;
  bool allow_coarse_dt = false;       // run even when dt > t_c / 5
  FreezeOptions freeze;               // frozen grains (simulation.hpp); off by default
  int sample_every_steps = 10;        // trajectory sampling
};

struct TrajectorySample {
  double t_s, x_m, z_m, phi_rad, vx_mps, vz_mps, omega_radps;
  int grain_contacts;
};

struct ImpactResult {
  Outcome outcome = Outcome::Unresolved;
  std::string reason;                  // ricochet | rest | bed_edge | t_max | clock
  double speed_mps = 0.0, froude = 0.0, angle_rad = 0.0, gravity_mps2 = 0.0;
  double radius_m = 0.0;
  double simulated_mass_kg = 0.0;      // the body the DEM integrates (slab of mass_thickness_m, 1 m disc or sphere) [kg]
  double mass_thickness_m = 1.0;       // what simulated_mass_kg is divided by: the slab thickness, else 1 m
  double mass_per_length_kgpm = 0.0;   // simulated_mass_kg / mass_thickness_m (the DRFT's mass_per_length_kgpm)
  std::string mass_convention;         // of mass_per_length_kgpm: "per_metre" (slab, disc) or "sphere_monolayer"
  double dt_s = 0.0;
  double collision_duration_s = 0.0;   // Hertz duration of a smallest-grain contact at the launch speed
  std::string dt_warning;
  double first_contact_time_s = -1.0, end_time_s = 0.0;
  double max_depth_m = 0.0;            // lowest point, from the initial surface
  double x_at_max_depth_m = 0.0;
  double final_depth_m = 0.0;          // at the end time (rest: the rest window's start)
  double final_x_m = 0.0;
  double launch_x_m = 0.0;             // centre at t = 0 (the nominal launch: lowest point h R above the surface)
  double launch_advance_s = 0.0;       // the disc started this much earlier on the same parabola, clear of the
                                       // grains standing above the mean surface (times count from the launch)
  double exit_speed_mps = 0.0;         // ricochet: speed and angle above the horizontal at the exit
  double exit_angle_deg = 0.0;
  std::int64_t steps = 0;
  double integrated_grain_steps = 0.0; // grain-steps integrated (steps x grains without frozen grains)
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;            // CPU time of the running thread (independent of other load)
  std::vector<TrajectorySample> trajectory;
};

struct ImpactCallbacks {
  std::function<void(const Simulation&)> frame;  // called every frame_every_steps
  double frame_every_s = 0.0;                    // 0: no frames
  ProgressFn progress;                           // (t, t_max)
};

// The launch x of the centre: spec.launch.x_m, or the left wall + 0.2 of the bed width.
double launch_x_m(const Bed& bed, const ImpactSpec& spec);
// Throws ConfigError (launch.x_m, time.dt_s) when the run would be meaningless (see above).
void check_impact_preconditions(const Bed& bed, const ContactLaw& law, const ImpactSpec& spec);

// The projectile at the start of the run (docs/dem.md, launch): the nominal launch state moved back
// along its free-flight parabola by `advance_s` until it touches no grain. Other engines (the LAMMPS
// export) start from exactly this state.
struct LaunchState {
  DiscBody disc;             // position, velocity, spin, mass and inertia at the start of the run
  double advance_s = 0.0;    // the start precedes the nominal launch (t = 0) by this much
  double nominal_x_m = 0.0;  // centre x at t = 0
  double speed_mps = 0.0;    // launch speed |v0|
};
LaunchState launch_state(const Bed& bed, const ImpactSpec& spec);
// The time step of an impact (t_c / steps_per_contact at the largest expected speed, or time.dt_s).
TimeStepChoice impact_time_step(const Bed& bed, const ContactLaw& law, const ImpactSpec& spec);
// The classifier geometry of an impact on this bed (surface, bed_edge limits).
ClassifierGeometry classifier_geometry(const Bed& bed, const ImpactSpec& spec);
// Copies a classifier verdict into a result (outcome, reason, times, depths, exit state).
void apply_verdict(const OutcomeVerdict& v, ImpactResult& r);

// Runs one impact on a copy of the bed's state; `bed` is not modified. Checks the
// preconditions first; throws DemStateError when the state becomes unphysical.
ImpactResult run_impact(const Bed& bed, const ContactLaw& law, const ImpactSpec& spec,
                        const ImpactCallbacks& callbacks = {});

}  // namespace drft::dem
