#include "drft/dem/intrusion.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "drft/dem/time_step.hpp"

namespace drft::dem {

namespace {

// Drive body `get` (already added to sim) until it has travelled `travel`.
template <class Body>
IntrusionResult drive(Simulation& sim, const Bed& bed, Body& (Simulation::*get)(int), int k,
                      double speed, double travel, int every, const IntrusionCallbacks& cb) {
  const auto wall_start = std::chrono::steady_clock::now();
  IntrusionResult r;
  const auto total_steps = static_cast<std::int64_t>(std::ceil(travel / (speed * sim.dt_s())));
  const int n = std::max(1, every);
  const double thickness = per_metre_thickness(bed.mass_model, bed.thickness_m);
  const std::int64_t frame_every =
      cb.frame_every_s > 0.0 ? std::max<std::int64_t>(1, std::llround(cb.frame_every_s / sim.dt_s())) : 0;
  if (cb.frame && frame_every > 0) cb.frame(sim);
  IntrusionSample acc;
  int in_window = 0;
  for (std::int64_t s = 0; s < total_steps; ++s) {
    sim.step();
    const Body& b = (sim.*get)(k);
    acc.t_s += sim.time_s();
    acc.x_m += b.x_m;
    acc.z_m += b.z_m;
    acc.fx_npm += b.fx_n;  // [N] of the simulated body, divided by the thickness below
    acc.fz_npm += b.fz_n;
    acc.torque_nmpm += b.torque_nm;
    acc.contacts += b.grain_contacts;
    if (++in_window == n || s + 1 == total_steps) {
      const double w = 1.0 / in_window;
      const double wf = w / thickness;  // forces per metre of thickness
      IntrusionSample out{acc.t_s * w, acc.x_m * w, acc.z_m * w, acc.z_m * w - bed.surface_z_m,
                          acc.fx_npm * wf, acc.fz_npm * wf, acc.torque_nmpm * wf, acc.contacts * w};
      r.samples.push_back(out);
      acc = IntrusionSample{};
      in_window = 0;
    }
    if (cb.frame && frame_every > 0 && sim.steps() % frame_every == 0) cb.frame(sim);
    if (cb.progress && sim.steps() % 1000 == 0) cb.progress(speed * sim.time_s(), travel);
  }
  r.steps = sim.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace

IntrusionResult run_plate_intrusion(const Bed& bed, const ContactLaw& law, const PlateSpec& spec,
                                    const IntrusionCallbacks& cb) {
  PlateBody p;
  p.length_m = spec.length_m;
  p.half_thickness_m = spec.half_thickness_m;
  p.beta_rad = spec.beta_rad;
  p.vx_mps = spec.speed_mps * std::cos(spec.gamma_rad);
  p.vz_mps = spec.speed_mps * std::sin(spec.gamma_rad);
  p.x_m = spec.x_m ? *spec.x_m : 0.5 * (bed.walls.left_x_m + bed.walls.right_x_m);
  const double extent = 0.5 * spec.length_m * std::fabs(std::sin(spec.beta_rad)) + spec.half_thickness_m;
  p.z_m = bed.surface_z_m + (spec.start_depth_m ? *spec.start_depth_m : -extent - 0.5 * bed.grains.min_radius());
  // Relative speed at a contact is the drive speed plus grain motion; resolve it at 10x.
  const TimeStepChoice ts = choose_time_step(law, bed.grains, std::max(10.0 * spec.speed_mps, 0.01),
                                             spec.dt_s, spec.steps_per_contact);
  enforce_time_step(ts, spec.allow_coarse_dt);
  Simulation sim = make_simulation(bed, law, ts.dt_s);
  const int k = sim.add_plate(p);
  IntrusionResult r = drive<PlateBody>(sim, bed, &Simulation::plate, k, spec.speed_mps, spec.travel_m,
                                       spec.sample_every_steps, cb);
  r.dt_s = ts.dt_s;
  r.collision_duration_s = ts.collision_duration_s;
  r.dt_warning = ts.warning;
  return r;
}

IntrusionResult run_disc_intrusion(const Bed& bed, const ContactLaw& law, const DiscIntrusionSpec& spec,
                                   const IntrusionCallbacks& cb) {
  DiscBody d;
  d.radius_m = spec.radius_m;
  d.motion = BodyMotion::Driven;
  d.vx_mps = spec.speed_mps * std::cos(spec.gamma_rad);
  d.vz_mps = spec.speed_mps * std::sin(spec.gamma_rad);
  d.omega_radps = spec.spin_radps;
  d.x_m = spec.x_m ? *spec.x_m : 0.5 * (bed.walls.left_x_m + bed.walls.right_x_m);
  d.z_m = bed.surface_z_m + (spec.start_depth_m ? *spec.start_depth_m : -spec.radius_m);
  const double v = std::max(10.0 * (spec.speed_mps + std::fabs(spec.spin_radps) * spec.radius_m), 0.01);
  const TimeStepChoice ts = choose_time_step(law, bed.grains, v, spec.dt_s, spec.steps_per_contact);
  enforce_time_step(ts, spec.allow_coarse_dt);
  Simulation sim = make_simulation(bed, law, ts.dt_s);
  const int k = sim.add_disc(d);
  IntrusionResult r = drive<DiscBody>(sim, bed, &Simulation::disc, k, spec.speed_mps, spec.travel_m,
                                      spec.sample_every_steps, cb);
  r.dt_s = ts.dt_s;
  r.collision_duration_s = ts.collision_duration_s;
  r.dt_warning = ts.warning;
  return r;
}

ForceSlope fit_force_slope(const IntrusionResult& r, double length_m, double lo, double hi) {
  double sx = 0, sxx = 0, sfx = 0, sfz = 0, sxfx = 0, sxfz = 0;
  int n = 0;
  for (const auto& s : r.samples) {
    if (s.depth_m < lo || s.depth_m > hi) continue;
    const double fx = s.fx_npm / length_m, fz = s.fz_npm / length_m;
    sx += s.depth_m; sxx += s.depth_m * s.depth_m;
    sfx += fx; sfz += fz; sxfx += s.depth_m * fx; sxfz += s.depth_m * fz;
    ++n;
  }
  ForceSlope f;
  f.samples = n;
  const double den = n * sxx - sx * sx;
  if (n >= 2 && den > 0.0) {
    f.dfx_per_length_ddepth = (n * sxfx - sx * sfx) / den;
    f.dfz_per_length_ddepth = (n * sxfz - sx * sfz) / den;
  }
  return f;
}

}  // namespace drft::dem
