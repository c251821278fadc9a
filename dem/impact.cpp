#include "drft/dem/impact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "drft/common/units.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {

namespace {

void classify_at_rest(const ImpactOutcomeOptions& o, ImpactResult& r, const DiscBody& b) {
  r.final_depth_m = b.z_m + b.radius_m;
  const bool shallow = r.final_depth_m <= o.kappa * r.max_depth_m;
  const bool travelled = std::fabs(b.x_m - r.x_at_max_depth_m) >= o.rollout_travel_over_radius * b.radius_m;
  r.outcome = shallow && travelled ? Outcome::RollOut : Outcome::FullStop;
}

TrajectorySample sample(const Simulation& sim, const DiscBody& b) {
  return {sim.time_s(), b.x_m, b.z_m, b.phi_rad, b.vx_mps, b.vz_mps, b.omega_radps, b.grain_contacts};
}

}  // namespace

ImpactResult run_impact(const Bed& bed, const ContactLaw& law, const ImpactSpec& spec,
                        const ImpactCallbacks& cb) {
  const auto wall_start = std::chrono::steady_clock::now();
  ImpactResult r;
  const double g = bed.gravity_mps2;
  const double R = spec.projectile.radius_m;
  const ImpactLaunch& l = spec.launch;
  r.gravity_mps2 = g;
  r.radius_m = R;
  r.angle_rad = l.angle_rad;
  r.speed_mps = l.speed_mps ? *l.speed_mps : speed_from_froude(l.froude.value_or(0.0), g, R);
  r.froude = froude(r.speed_mps, g, R);

  DiscBody disc;
  disc.radius_m = R;
  disc.mass_kg = grain_mass(bed.mass_model, spec.projectile.density_kgpm3, R, bed.thickness_m);
  disc.inertia_kgm2 = spec.projectile.inertia_factor * disc.mass_kg * R * R;
  disc.motion = BodyMotion::Free;
  disc.x_m = l.x_m ? *l.x_m : bed.walls.left_x_m + 0.2 * bed.walls.width_m();
  disc.z_m = bed.surface_z_m - R - l.height_over_radius * R;
  disc.vx_mps = r.speed_mps * std::cos(l.angle_rad);
  disc.vz_mps = r.speed_mps * std::sin(l.angle_rad);
  disc.omega_radps = l.spin_radps;
  r.mass_kg = disc.mass_kg;
  r.mass_per_length_kgpm = disc.mass_kg / per_metre_thickness(bed.mass_model, bed.thickness_m);

  const double v_max = std::sqrt(r.speed_mps * r.speed_mps + 2.0 * g * l.height_over_radius * R);
  const TimeStepChoice ts = choose_time_step(law, bed.grains, std::max(v_max, 1e-6), spec.dt_s,
                                             spec.steps_per_contact);
  r.dt_s = ts.dt_s;
  r.contact_time_s = ts.contact_time_s;
  r.dt_warning = ts.warning;

  Simulation sim = make_simulation(bed, law, ts.dt_s);
  const int k = sim.add_disc(disc);
  const ImpactOutcomeOptions& o = spec.outcome;
  const double tscale = time_scale(g, R), vscale = velocity_scale(g, R);
  const double t_max = o.t_max_scaled * tscale;
  const double dwell = o.rest_dwell_scaled * tscale;
  const double edge = 2.0 * 2.0 * bed.grains.max_radius();
  const std::int64_t frame_every =
      cb.frame_every_s > 0.0 ? std::max<std::int64_t>(1, std::llround(cb.frame_every_s / ts.dt_s)) : 0;
  if (cb.frame && frame_every > 0) cb.frame(sim);
  double rest_since = -1.0;
  r.trajectory.push_back(sample(sim, sim.disc(k)));
  const int every = std::max(1, spec.sample_every_steps);
  bool done = false;
  while (!done) {
    sim.step();
    const DiscBody& b = sim.disc(k);
    const double depth = b.z_m + R - bed.surface_z_m;
    if (b.grain_contacts > 0 && r.first_contact_s < 0.0) r.first_contact_s = sim.time_s();
    if (depth > r.max_depth_m) {
      r.max_depth_m = depth;
      r.x_at_max_depth_m = b.x_m;
    }
    if (sim.steps() % every == 0) r.trajectory.push_back(sample(sim, b));
    if (cb.frame && frame_every > 0 && sim.steps() % frame_every == 0) cb.frame(sim);
    if (cb.progress && sim.steps() % 1000 == 0) cb.progress(sim.time_s(), t_max);

    const bool touched = r.first_contact_s >= 0.0;
    if (touched && b.grain_contacts == 0 && depth < 0.0 && b.vz_mps < 0.0) {
      const double apex = -depth + b.vz_mps * b.vz_mps / (2.0 * g);
      if (apex >= o.ricochet_min_apex_over_radius * R) {
        r.outcome = Outcome::Ricochet;
        r.reason = "ricochet";
        r.final_depth_m = depth;
        done = true;
        continue;
      }
    }
    const double speed = std::hypot(b.vx_mps, b.vz_mps) + std::fabs(b.omega_radps) * R;
    if (touched && speed < o.rest_speed_scaled * vscale) {
      if (rest_since < 0.0) rest_since = sim.time_s();
      if (sim.time_s() - rest_since >= dwell) {
        classify_at_rest(o, r, b);
        r.reason = "rest";
        done = true;
        continue;
      }
    } else {
      rest_since = -1.0;
    }
    if (bed.walls.has_sides &&
        (b.x_m - R < bed.walls.left_x_m + edge || b.x_m + R > bed.walls.right_x_m - edge)) {
      classify_at_rest(o, r, b);
      r.reason = "bed_edge";
      done = true;
      continue;
    }
    if (sim.time_s() >= t_max) {
      r.outcome = Outcome::Unresolved;
      r.reason = "t_max";
      r.final_depth_m = depth;
      done = true;
    }
  }
  if (r.trajectory.back().t_s != sim.time_s()) r.trajectory.push_back(sample(sim, sim.disc(k)));
  if (cb.frame && frame_every > 0 && sim.steps() % frame_every != 0) cb.frame(sim);
  r.end_time_s = sim.time_s();
  r.steps = sim.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace drft::dem
