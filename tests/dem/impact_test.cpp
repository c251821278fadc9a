// Impacts and driven intrusions on a small settled bed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/impact.hpp"
#include "drft/dem/intrusion.hpp"

namespace drft::dem {
namespace {

constexpr double kD = 2.4e-3;  // grain diameter [m]

ContactLaw law() {
  ContactParams p;
  p.youngs_modulus_pa = 5e9;
  return make_contact_law(p);
}

const Bed& small_bed() {
  static const Bed bed = [] {
    DepositSpec s;
    s.grain_count = 420;
    s.mean_diameter_m = kD;
    s.width_m = 42 * kD;
    s.seed = 4;
    s.mass_model = MassModel::Disc;  // unit thickness, with the stiffness chosen for it (E = 5e9 Pa)
    return build_bed(s, law());
  }();
  return bed;
}

ImpactSpec spec(double froude, double angle_deg) {
  ImpactSpec s;
  s.projectile.radius_m = 3 * kD;
  s.launch.froude = froude;
  s.launch.angle_rad = deg_to_rad(angle_deg);
  s.outcome.t_max_scaled = 60;
  return s;
}

TEST(Impact, FastShallowLaunchRicochets) {
  const ImpactResult r = run_impact(small_bed(), law(), spec(12, 20));
  EXPECT_EQ(r.outcome, Outcome::Ricochet) << r.reason;
  EXPECT_GT(r.max_depth_m, 0.0);
  const auto& end = r.trajectory.back();
  EXPECT_LT(end.vz_mps, 0.0);                              // moving up
  EXPECT_LT(end.z_m + r.radius_m, 0.0);                    // lowest point above the initial surface
  EXPECT_EQ(end.grain_contacts, 0);
}

TEST(Impact, SlowSteepLaunchStops) {
  const ImpactResult r = run_impact(small_bed(), law(), spec(2, 80));
  EXPECT_EQ(r.outcome, Outcome::FullStop) << r.reason;
  EXPECT_EQ(r.reason, "rest");
  EXPECT_GT(r.max_depth_m, 0.0);
  // At rest (excursion rule): over the window after the end time the centre stays within 0.02 R
  // and turns less than 0.02 rad, read off the recorded trajectory.
  const double window = time_scale(9.81, r.radius_m);
  double x0 = 1e9, x1 = -1e9, z0 = 1e9, z1 = -1e9, p0 = 1e9, p1 = -1e9;
  int n = 0;
  for (const auto& q : r.trajectory) {
    if (q.t_s < r.end_time_s || q.t_s > r.end_time_s + window) continue;
    x0 = std::min(x0, q.x_m), x1 = std::max(x1, q.x_m), z0 = std::min(z0, q.z_m), z1 = std::max(z1, q.z_m);
    p0 = std::min(p0, q.phi_rad), p1 = std::max(p1, q.phi_rad);
    ++n;
  }
  ASSERT_GT(n, 10);
  EXPECT_GE(r.trajectory.back().t_s, r.end_time_s + window * (1 - 1e-9));
  EXPECT_LT(std::hypot(x1 - x0, z1 - z0), 0.02 * r.radius_m);
  EXPECT_LT(p1 - p0, 0.02);
}

TEST(Impact, SpeedRestRuleStillAvailable) {
  ImpactSpec s = spec(2, 80);
  s.outcome.rest_rule = RestRule::Speed;
  const ImpactResult r = run_impact(small_bed(), law(), s);
  EXPECT_EQ(r.reason, "rest");
  const auto& end = r.trajectory.back();
  const double vs = velocity_scale(9.81, r.radius_m);
  EXPECT_LT(std::hypot(end.vx_mps, end.vz_mps) + std::fabs(end.omega_radps) * r.radius_m, 0.01 * vs);
}

TEST(Impact, LaunchStateMatchesSpec) {
  ImpactSpec s = spec(8, 30);
  s.outcome.t_max_scaled = 0.05;  // a few steps of free flight only
  const ImpactResult r = run_impact(small_bed(), law(), s);
  const double v0 = speed_from_froude(8, 9.81, 3 * kD);
  EXPECT_NEAR(r.speed_mps, v0, 1e-12);
  // The nominal state (lowest point on the surface at t = 0) lies on the parabola the disc starts on,
  // tau = launch_advance_s earlier, where it touches no grain.
  const double tau = r.launch_advance_s, vx = v0 * std::cos(deg_to_rad(30)), vz = v0 * std::sin(deg_to_rad(30));
  const auto& first = r.trajectory.front();
  EXPECT_NEAR(first.t_s, -tau, 1e-15);
  EXPECT_NEAR(first.vx_mps, vx, 1e-12);
  EXPECT_NEAR(first.vz_mps, vz - 9.81 * tau, 1e-12);
  EXPECT_NEAR(first.x_m, r.launch_x_m - vx * tau, 1e-12);
  EXPECT_NEAR(first.z_m, -3 * kD - vz * tau + 0.5 * 9.81 * tau * tau, 1e-12);
  const Particles& g = small_bed().grains;
  for (std::size_t i = 0; i < g.size(); ++i) {
    ASSERT_GE(std::hypot(g.x_m[i] - first.x_m, g.z_m[i] - first.z_m), g.radius_m[i] + 3 * kD) << i;
  }
  EXPECT_EQ(r.outcome, Outcome::Unresolved);
  EXPECT_EQ(r.reason, "t_max");
}

// A launch right above the grain standing highest above the mean surface would start inside it: the run
// starts earlier on the parabola, clear of it.
TEST(Impact, LaunchAboveAProtrudingGrainStartsEarlierOnItsParabola) {
  const Particles& g = small_bed().grains;
  const double lo = 0.3 * small_bed().walls.width_m(), hi = 0.7 * small_bed().walls.width_m();
  std::size_t top = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.x_m[i] < lo || g.x_m[i] > hi) continue;  // away from the walls
    if (g.x_m[top] < lo || g.x_m[top] > hi || g.z_m[i] - g.radius_m[i] < g.z_m[top] - g.radius_m[top]) top = i;
  }
  ASSERT_LT(g.z_m[top] - g.radius_m[top], 0.0);  // above the mean surface z = 0
  ImpactSpec s = spec(6, 60);
  s.launch.x_m = g.x_m[top];
  s.outcome.t_max_scaled = 0.05;
  const ImpactResult r = run_impact(small_bed(), law(), s);
  EXPECT_GT(r.launch_advance_s, 0.0);
  const auto& first = r.trajectory.front();
  EXPECT_GE(std::hypot(g.x_m[top] - first.x_m, g.z_m[top] - first.z_m), g.radius_m[top] + 3 * kD);
  EXPECT_LT(r.launch_advance_s * r.speed_mps, 3 * kD);  // no more than a radius back along the path
}

// The same launch point, but so slow and flat that the parabola's apex (v^2 sin^2 / 2g, a tiny
// fraction of a grain) lies below that grain's top: no free flight reaches the launch point from
// above, so the run is refused (before, the walk-back went past the apex and started the disc
// below the grain, deep in the bed).
TEST(Impact, ALaunchNoFreeFlightCanReachIsRefused) {
  const Particles& g = small_bed().grains;
  const double lo = 0.3 * small_bed().walls.width_m(), hi = 0.7 * small_bed().walls.width_m();
  std::size_t top = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.x_m[i] < lo || g.x_m[i] > hi) continue;
    if (g.x_m[top] < lo || g.x_m[top] > hi || g.z_m[i] - g.radius_m[i] < g.z_m[top] - g.radius_m[top]) top = i;
  }
  ImpactSpec s = spec(0.05, 10);
  s.launch.x_m = g.x_m[top];
  try {
    run_impact(small_bed(), law(), s);
    FAIL() << "a launch inside the grains was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "launch.height_over_radius");
    EXPECT_NE(std::string(e.what()).find("its free-flight path back to the apex never clears them"), std::string::npos)
        << e.what();
  }
}

TEST(Impact, SameInputsGiveBitIdenticalTrajectories) {
  ImpactSpec s = spec(6, 45);
  s.outcome.t_max_scaled = 3;
  const ImpactResult a = run_impact(small_bed(), law(), s);
  const ImpactResult b = run_impact(small_bed(), law(), s);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    ASSERT_EQ(a.trajectory[k].x_m, b.trajectory[k].x_m);
    ASSERT_EQ(a.trajectory[k].z_m, b.trajectory[k].z_m);
    ASSERT_EQ(a.trajectory[k].omega_radps, b.trajectory[k].omega_radps);
  }
}

TEST(PlateIntrusion, PlateInEmptySpaceFeelsNoForce) {
  Bed empty = small_bed();
  PlateSpec p;
  p.length_m = 6 * kD;
  p.start_depth_m = -0.05;  // far above the grains
  p.gamma_rad = deg_to_rad(-90);  // moving up, away from them
  p.travel_m = 0.001;
  p.speed_mps = 0.05;
  const IntrusionResult r = run_plate_intrusion(empty, law(), p);
  for (const auto& s : r.samples) {
    EXPECT_EQ(s.fx_npm, 0.0);
    EXPECT_EQ(s.fz_npm, 0.0);
  }
}

TEST(PlateIntrusion, HorizontalPlatePushedDownFeelsGrowingUpwardForce) {
  PlateSpec p;
  p.length_m = 6 * kD;
  p.speed_mps = 0.05;
  p.travel_m = 6 * kD;
  p.sample_every_steps = 50;
  const IntrusionResult r = run_plate_intrusion(small_bed(), law(), p);
  ASSERT_GT(r.samples.size(), 20u);
  EXPECT_LT(r.samples.front().depth_m, 0.0);
  EXPECT_NEAR(r.samples.back().depth_m, p.travel_m + r.samples.front().depth_m, 2 * kD);
  double first = 0.0, second = 0.0;
  const std::size_t n = r.samples.size();
  for (std::size_t k = 0; k < n / 2; ++k) first += r.samples[k].fz_npm;
  for (std::size_t k = n / 2; k < n; ++k) second += r.samples[k].fz_npm;
  EXPECT_LT(second, 0.0);          // grains push the plate up (z is down)
  EXPECT_LT(second, 1.5 * first);  // deeper -> larger resisting force
  const ForceSlope f = fit_force_slope(r, p.length_m, 2 * kD, 10 * kD);
  EXPECT_GT(f.samples, 5);
  EXPECT_LT(f.dfz_per_length_ddepth, 0.0);
}

}  // namespace
}  // namespace drft::dem
