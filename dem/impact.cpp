#include "drft/dem/impact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Speed the time step must resolve: the launch speed plus the fall from the launch height.
double largest_speed_mps(const Bed& bed, const ImpactSpec& spec, double speed) {
  const double h = spec.launch.height_over_radius * spec.projectile.radius_m;
  return std::max(std::sqrt(speed * speed + 2.0 * bed.gravity_mps2 * h), 1e-6);
}

double launch_speed_mps(const Bed& bed, const ImpactSpec& spec) {
  const ImpactLaunch& l = spec.launch;
  return l.speed_mps ? *l.speed_mps : speed_from_froude(l.froude.value_or(0.0), bed.gravity_mps2, spec.projectile.radius_m);
}

// The bed_edge margin: two of the largest grain diameters from a side wall.
double edge_margin_m(const Bed& bed) { return 2.0 * 2.0 * bed.grains.max_radius(); }

// Times are reported from the nominal launch: the simulation starts `advance` earlier.
ProjectileState state_of(const Simulation& sim, const DiscBody& b, double advance) {
  return {sim.time_s() - advance, b.x_m, b.z_m, b.phi_rad, b.vx_mps, b.vz_mps, b.omega_radps, b.grain_contacts};
}

TrajectorySample sample(const ProjectileState& s) {
  return {s.t_s, s.x_m, s.z_m, s.phi_rad, s.vx_mps, s.vz_mps, s.omega_radps, s.grain_contacts};
}

void check_finite(const ProjectileState& s, std::int64_t step) {
  for (const double v : {s.x_m, s.z_m, s.phi_rad, s.vx_mps, s.vz_mps, s.omega_radps}) {
    if (!std::isfinite(v)) {
      throw DemStateError("DEM state at step " + std::to_string(step) + ": the projectile has a non-finite state");
    }
  }
}

DiscBody make_projectile(const Bed& bed, const ImpactSpec& spec, double speed) {
  const double R = spec.projectile.radius_m;
  const ImpactLaunch& l = spec.launch;
  DiscBody disc;
  disc.radius_m = R;
  disc.mass_kg = grain_mass(bed.mass_model, spec.projectile.density_kgpm3, R, bed.thickness_m);
  disc.inertia_kgm2 = spec.projectile.inertia_factor * disc.mass_kg * R * R;
  disc.motion = BodyMotion::Free;
  disc.x_m = launch_x_m(bed, spec);
  disc.z_m = bed.surface_z_m - R - l.height_over_radius * R;
  disc.vx_mps = speed * std::cos(l.angle_rad);
  disc.vz_mps = speed * std::sin(l.angle_rad);
  disc.omega_radps = l.spin_radps;
  return disc;
}

bool overlaps_a_grain(const Bed& bed, const DiscBody& d) {
  const Particles& p = bed.grains;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double reach = p.radius_m[i] + d.radius_m;
    const double dx = p.x_m[i] - d.x_m, dz = p.z_m[i] - d.z_m;
    if (std::fabs(dx) < reach && std::fabs(dz) < reach && dx * dx + dz * dz < reach * reach) return true;
  }
  return false;
}

// Grains stand above the bed's mean surface, so a disc whose lowest point is at the surface may
// start inside one. The nominal launch state (lowest point h R above the surface at x, velocity v0)
// is kept exactly: the disc starts earlier on the same free-flight parabola, by the shortest
// advance (in steps of 1 % of R along the path) at which it touches no grain. Returns the advance [s].
double clear_the_grains(const Bed& bed, DiscBody& d, double g) {
  if (!overlaps_a_grain(bed, d)) return 0.0;
  const double speed = std::max(std::hypot(d.vx_mps, d.vz_mps), 1e-9);
  const double step = 0.01 * d.radius_m / speed;
  // Back along the parabola only up to its apex (z is depth: the disc moves down, vz > 0): before
  // the apex the free flight came from below, which is no launch.
  const double apex_tau = g > 0.0 && d.vz_mps > 0.0 ? d.vz_mps / g : 1e300;
  const DiscBody nominal = d;
  for (int k = 0; k <= 100000; ++k) {
    const double tau = (k + 1) * step;  // back along the parabola: x - vx tau, z - vz tau + g tau^2 / 2
    if (tau > apex_tau) break;
    d.x_m = nominal.x_m - nominal.vx_mps * tau;
    d.z_m = nominal.z_m - nominal.vz_mps * tau + 0.5 * g * tau * tau;
    d.vz_mps = nominal.vz_mps - g * tau;
    d.phi_rad = nominal.phi_rad - nominal.omega_radps * tau;
    if (!overlaps_a_grain(bed, d)) return tau;
  }
  throw ConfigError("launch.height_over_radius",
                    "launch.height_over_radius: the projectile overlaps grains at the launch point and its free-flight path back to the "
                    "apex never clears them (grains stand above the mean surface by more than the apex height); "
                    "raise launch.height_over_radius or launch faster");
}

}  // namespace

void apply_verdict(const OutcomeVerdict& v, ImpactResult& r) {
  r.outcome = v.outcome;
  r.reason = v.reason;
  r.first_contact_time_s = v.first_contact_time_s;
  r.end_time_s = v.end_time_s;
  r.max_depth_m = v.max_depth_m;
  r.x_at_max_depth_m = v.x_at_max_depth_m;
  r.final_depth_m = v.final_depth_m;
  r.final_x_m = v.final_x_m;
  r.exit_speed_mps = v.exit_speed_mps;
  r.exit_angle_deg = v.exit_angle_deg;
}

double launch_x_m(const Bed& bed, const ImpactSpec& spec) {
  return spec.launch.x_m ? *spec.launch.x_m : bed.walls.left_x_m + 0.2 * bed.walls.width_m();
}

void check_impact_preconditions(const Bed& bed, const ContactLaw& law, const ImpactSpec& spec) {
  const double x = launch_x_m(bed, spec), R = spec.projectile.radius_m, margin = edge_margin_m(bed);
  if (bed.walls.has_sides && !(x - R > bed.walls.left_x_m + margin && x + R < bed.walls.right_x_m - margin)) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "launch.x_m = %.6g: the launch point must lie inside the bed, more than the projectile radius plus "
                  "two grain diameters (%.4g m) from each side wall, i.e. in (%.6g, %.6g) m",
                  x, R + margin, bed.walls.left_x_m + R + margin, bed.walls.right_x_m - R - margin);
    throw ConfigError("launch.x_m", buf);
  }
  const TimeStepChoice ts = choose_time_step(law, bed.grains, largest_speed_mps(bed, spec, launch_speed_mps(bed, spec)),
                                             spec.dt_s, spec.steps_per_contact);
  enforce_time_step(ts, spec.allow_coarse_dt);
}

LaunchState launch_state(const Bed& bed, const ImpactSpec& spec) {
  LaunchState l;
  l.speed_mps = launch_speed_mps(bed, spec);
  l.disc = make_projectile(bed, spec, l.speed_mps);
  l.nominal_x_m = l.disc.x_m;
  l.advance_s = clear_the_grains(bed, l.disc, bed.gravity_mps2);
  return l;
}

TimeStepChoice impact_time_step(const Bed& bed, const ContactLaw& law, const ImpactSpec& spec) {
  return choose_time_step(law, bed.grains, largest_speed_mps(bed, spec, launch_speed_mps(bed, spec)), spec.dt_s,
                          spec.steps_per_contact);
}

ClassifierGeometry classifier_geometry(const Bed& bed, const ImpactSpec& spec) {
  ClassifierGeometry geo{bed.gravity_mps2, spec.projectile.radius_m, bed.surface_z_m, std::nullopt, std::nullopt};
  if (bed.walls.has_sides) {
    geo.left_limit_m = bed.walls.left_x_m + edge_margin_m(bed);
    geo.right_limit_m = bed.walls.right_x_m - edge_margin_m(bed);
  }
  return geo;
}

ImpactResult run_impact(const Bed& bed, const ContactLaw& law, const ImpactSpec& spec, const ImpactCallbacks& cb) {
  check_impact_preconditions(bed, law, spec);
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  ImpactResult r;
  const double g = bed.gravity_mps2, R = spec.projectile.radius_m;
  r.gravity_mps2 = g;
  r.radius_m = R;
  r.angle_rad = spec.launch.angle_rad;
  const LaunchState launch = launch_state(bed, spec);
  r.speed_mps = launch.speed_mps;
  r.froude = froude(r.speed_mps, g, R);
  const DiscBody& disc = launch.disc;
  r.launch_x_m = launch.nominal_x_m;
  const double advance = launch.advance_s;
  r.launch_advance_s = advance;
  r.simulated_mass_kg = disc.mass_kg;
  r.mass_thickness_m = per_metre_thickness(bed.mass_model, bed.thickness_m);
  r.mass_per_length_kgpm = disc.mass_kg / r.mass_thickness_m;
  r.mass_convention = mass_convention(bed.mass_model);

  const TimeStepChoice ts = impact_time_step(bed, law, spec);
  r.dt_s = ts.dt_s;
  r.collision_duration_s = ts.collision_duration_s;
  r.dt_warning = ts.warning;

  Simulation sim = make_simulation(bed, law, ts.dt_s, 0.0, spec.freeze);
  const int k = sim.add_disc(disc);
  ImpactClassifier classifier(spec.outcome, classifier_geometry(bed, spec));
  const std::int64_t frame_every =
      cb.frame_every_s > 0.0 ? std::max<std::int64_t>(1, std::llround(cb.frame_every_s / ts.dt_s)) : 0;
  if (cb.frame && frame_every > 0) cb.frame(sim);
  ProjectileState s = state_of(sim, sim.disc(k), advance);
  r.trajectory.push_back(sample(s));
  const int every = std::max(1, spec.sample_every_steps);
  bool done = false;
  while (!done) {
    const double t_before = sim.time_s();
    sim.step();
    s = state_of(sim, sim.disc(k), advance);
    check_finite(s, sim.steps());
    if (sim.steps() % every == 0) r.trajectory.push_back(sample(s));
    if (cb.frame && frame_every > 0 && sim.steps() % frame_every == 0) cb.frame(sim);
    if (cb.progress && sim.steps() % 1000 == 0) cb.progress(s.t_s, classifier.t_max_s());
    if (!(sim.time_s() > t_before)) {  // dt below the resolution of t: the run cannot advance
      apply_verdict(classifier.verdict(), r);
      r.outcome = Outcome::Unresolved;
      r.reason = "clock: the time step no longer advances the time";
      r.end_time_s = s.t_s;
      break;
    }
    done = classifier.update(s);
    if (done) apply_verdict(classifier.verdict(), r);
  }
  if (r.trajectory.back().t_s != s.t_s) r.trajectory.push_back(sample(s));
  if (cb.frame && frame_every > 0 && sim.steps() % frame_every != 0) cb.frame(sim);
  r.steps = sim.steps();
  r.integrated_grain_steps = sim.integrated_grain_steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.cpu_seconds = thread_cpu_seconds() - cpu_start;
  return r;
}

}  // namespace drft::dem
