// A projectile disc launched into a settled bed, classified with the
// project's outcome rules (physics.md D11), depth measured from the bed's
// initial surface z = 0 (z is depth, positive down).
//
//   ricochet  : after touching grains, the disc has no grain contact, its lowest
//               point is above the surface and it moves up (vz < 0), and its
//               ballistic apex (lowest point) is >= ricochet_min_apex_over_radius R
//   rest      : |v| + |omega| R < rest_speed_scaled sqrt(g R) for rest_dwell_scaled sqrt(R/g)
//   at rest   : roll-out when final lowest-point depth <= kappa d_max AND the centre
//               moved >= rollout_travel_over_radius R horizontally after d_max;
//               full-stop otherwise
//   bed edge  : the disc comes within 2 grain diameters of a side wall: classified
//               like rest (reason "bed_edge")
//   T_max     : unresolved (t_max_scaled sqrt(R/g))
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "drft/common/outcome.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/simulation.hpp"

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

struct ImpactOutcomeOptions {
  double kappa = 0.5;
  double rollout_travel_over_radius = 2.0;
  double rest_speed_scaled = 1e-2;
  double rest_dwell_scaled = 1.0;
  double ricochet_min_apex_over_radius = 0.0;
  double t_max_scaled = 100.0;
};

struct ImpactSpec {
  ProjectileSpec projectile;
  ImpactLaunch launch;
  ImpactOutcomeOptions outcome;
  double dt_s = 0.0;                  // <= 0: t_c / steps_per_contact at the launch speed
  double steps_per_contact = 30.0;
  int sample_every_steps = 10;        // trajectory sampling
};

struct TrajectorySample {
  double t_s, x_m, z_m, phi_rad, vx_mps, vz_mps, omega_radps;
  int grain_contacts;
};

struct ImpactResult {
  Outcome outcome = Outcome::Unresolved;
  std::string reason;                  // ricochet | rest | bed_edge | t_max
  double speed_mps = 0.0, froude = 0.0, angle_rad = 0.0, gravity_mps2 = 0.0;
  double radius_m = 0.0;
  double mass_kg = 0.0;                // the projectile body (slab, disc or sphere) [kg]
  double mass_per_length_kgpm = 0.0;   // per metre of thickness (the DRFT's mass_per_length_kgpm)
  double dt_s = 0.0, contact_time_s = 0.0;
  std::string dt_warning;
  double first_contact_s = -1.0, end_time_s = 0.0;
  double max_depth_m = 0.0;            // lowest point, from the initial surface
  double x_at_max_depth_m = 0.0;
  double final_depth_m = 0.0;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
  std::vector<TrajectorySample> trajectory;
};

struct ImpactCallbacks {
  std::function<void(const Simulation&)> frame;  // called every frame_every_steps
  double frame_every_s = 0.0;                    // 0: no frames
  ProgressFn progress;                           // (t, t_max)
};

// Runs one impact on a copy of the bed's state; `bed` is not modified.
ImpactResult run_impact(const Bed& bed, const ContactLaw& law, const ImpactSpec& spec,
                        const ImpactCallbacks& callbacks = {});

}  // namespace drft::dem
