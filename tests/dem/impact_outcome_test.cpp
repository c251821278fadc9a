// The outcome rules for grains (docs/physics.md D17) on synthetic projectile histories with known
// answers: a ringing stop that a speed threshold never sees, hops below and above the ricochet guard,
// the bed edge and the time limit.
#include <gtest/gtest.h>

#include <cmath>

#include "drft/common/units.hpp"
#include "drft/dem/impact_outcome.hpp"

namespace drft::dem {
namespace {

constexpr double kG = 9.81, kR = 8e-3;

ClassifierGeometry geometry() { return {kG, kR, 0.0, -1.0, 1.0}; }

double ts() { return time_scale(kG, kR); }  // sqrt(R/g) [s]

// Feeds states every `dt` from t0 to t1 given by f(t); returns true when decided.
template <class F>
bool feed(ImpactClassifier& c, double t0, double t1, double dt, F f) {
  for (double t = t0; t <= t1 + 1e-12; t += dt) {
    if (c.update(f(t))) return true;
  }
  return false;
}

// Sinks into the bed for 2 sqrt(R/g), then rings: centre within +-0.005 R at a frequency where the speed
// (about 0.3 sqrt(gR)) stays far above the D12 threshold 0.01 sqrt(gR).
ProjectileState ringing(double t) {
  const double t1 = 2 * ts();
  const double sink = 0.5 * kR * std::min(t, t1) / t1;  // centre goes 0.5 R down, then stays
  const double w = 60.0 / ts(), a = 0.005 * kR;
  const double ring = t > t1 ? a * std::sin(w * (t - t1)) : 0.0;
  ProjectileState s;
  s.t_s = t;
  s.x_m = ring;
  s.z_m = -kR + sink + ring;
  s.vx_mps = t > t1 ? a * w * std::cos(w * (t - t1)) : 0.0;
  s.vz_mps = t > t1 ? s.vx_mps : 0.5 * kR / t1;
  s.phi_rad = 0.001 * std::sin(w * t);
  s.grain_contacts = 3;
  return s;
}

TEST(ImpactRules, RingingStopIsRestWithTheWindowStartAsEndTime) {
  ImpactClassifier c(ImpactOutcomeOptions{}, geometry());
  const double dt = 1e-3 * ts();
  ASSERT_TRUE(feed(c, 0.0, 10 * ts(), dt, ringing));
  EXPECT_EQ(c.verdict().outcome, Outcome::FullStop);
  EXPECT_EQ(c.verdict().reason, "rest");
  // The first window that fits: it starts delta before the sinking ends (2 sqrt(R/g)), where the bounding
  // box of ringing (x range 0.01 R, z range 0.01 R) plus the last delta of sinking (0.25 R per sqrt(R/g),
  // below the ring's lowest point once past 0.005 R) has a diagonal of 0.02 R.
  const double delta = (std::sqrt(0.02 * 0.02 - 0.01 * 0.01) - 0.005) / 0.25 * ts();
  EXPECT_NEAR(c.verdict().end_time_s, 2 * ts() - delta, 2 * dt);
  EXPECT_NEAR(c.verdict().max_depth_m, 0.5 * kR + 0.005 * kR, 1e-3 * kR);
}

TEST(ImpactRules, RingingStopNeverSatisfiesTheSpeedRule) {
  ImpactOutcomeOptions o;
  o.rest_rule = RestRule::Speed;
  o.t_max_scaled = 10;
  ImpactClassifier c(o, geometry());
  ASSERT_TRUE(feed(c, 0.0, 11 * ts(), 1e-3 * ts(), ringing));
  EXPECT_EQ(c.verdict().outcome, Outcome::Unresolved);
  EXPECT_EQ(c.verdict().reason, "t_max");
}

TEST(ImpactRules, ExcursionJustAboveTheThresholdIsNotRest) {
  ImpactOutcomeOptions o;
  o.rest_excursion_over_radius = 0.009;  // the ringing's bounding-box diagonal is 0.01 sqrt(2) R = 0.014 R
  o.t_max_scaled = 10;
  ImpactClassifier c(o, geometry());
  ASSERT_TRUE(feed(c, 0.0, 11 * ts(), 1e-3 * ts(), ringing));
  EXPECT_EQ(c.verdict().reason, "t_max");
}

// Contact until t = 0, then ballistic flight of the centre from the surface with velocity (vx, vz) (z down).
ProjectileState hop(double t, double vx, double vz) {
  ProjectileState s;
  s.t_s = t;
  if (t <= 0.0) {
    s.z_m = -kR + 0.2 * kR;
    s.grain_contacts = 2;
    s.vx_mps = vx;
    s.vz_mps = vz;
    return s;
  }
  s.x_m = vx * t;
  s.z_m = -kR + vz * t + 0.5 * kG * t * t;
  s.vx_mps = vx;
  s.vz_mps = vz + kG * t;
  s.grain_contacts = 0;
  return s;
}

TEST(ImpactRules, HopBelowTheGuardIsNotARicochet) {
  // Apex of the lowest point h = vz^2 / (2 g) = 0.1 R, below the 0.3 R guard.
  const double vz = -std::sqrt(2 * kG * 0.1 * kR);
  ImpactClassifier c(ImpactOutcomeOptions{}, geometry());
  const double dt = 1e-3 * ts();
  EXPECT_FALSE(feed(c, -0.1 * ts(), 0.0, dt, [&](double t) { return hop(t, 1.0, vz); }));
  EXPECT_FALSE(feed(c, dt, 0.5 * (-2 * vz / kG), dt, [&](double t) { return hop(t, 1.0, vz); }));
  EXPECT_FALSE(c.decided());
}

TEST(ImpactRules, HopAboveTheGuardIsARicochetWithItsExitState) {
  const double vz = -std::sqrt(2 * kG * 0.5 * kR), vx = 0.8;  // apex 0.5 R
  ImpactClassifier c(ImpactOutcomeOptions{}, geometry());
  const double dt = 1e-4 * ts();
  feed(c, -0.1 * ts(), 0.0, dt, [&](double t) { return hop(t, vx, vz); });
  ASSERT_TRUE(feed(c, dt, ts(), dt, [&](double t) { return hop(t, vx, vz); }));
  EXPECT_EQ(c.verdict().outcome, Outcome::Ricochet);
  EXPECT_NEAR(c.verdict().exit_speed_mps, std::hypot(vx, vz), 1e-3 * std::hypot(vx, vz));
  EXPECT_NEAR(c.verdict().exit_angle_deg, rad_to_deg(std::atan2(-vz, vx)), 0.05);
  EXPECT_LT(c.verdict().end_time_s, 2 * dt);  // decided at the first state above the surface
}

TEST(ImpactRules, ZeroGuardTakesAnyExitAsARicochet) {
  ImpactOutcomeOptions o;
  o.ricochet_min_apex_over_radius = 0.0;
  const double vz = -std::sqrt(2 * kG * 0.01 * kR);
  ImpactClassifier c(o, geometry());
  const double dt = 1e-4 * ts();
  feed(c, -0.1 * ts(), 0.0, dt, [&](double t) { return hop(t, 0.3, vz); });
  ASSERT_TRUE(feed(c, dt, ts(), dt, [&](double t) { return hop(t, 0.3, vz); }));
  EXPECT_EQ(c.verdict().outcome, Outcome::Ricochet);
}

TEST(ImpactRules, ReachingTheBedEdgeIsUnresolved) {
  ImpactClassifier c(ImpactOutcomeOptions{}, geometry());
  ASSERT_TRUE(feed(c, 0.0, ts(), 1e-3 * ts(), [](double t) {
    ProjectileState s;
    s.t_s = t;
    s.x_m = 2.0 * t / ts();  // reaches x + R = 1 m (the right limit) before t = sqrt(R/g)
    s.z_m = -0.5 * kR;
    s.vx_mps = 2.0 / ts();
    s.grain_contacts = 1;
    return s;
  }));
  EXPECT_EQ(c.verdict().outcome, Outcome::Unresolved);
  EXPECT_EQ(c.verdict().reason, "bed_edge");
}

TEST(ImpactRules, RollOutNeedsTravelAndAShallowEnd) {
  // Down to 1 R at x = 0, then up to 0.2 R while moving 3 R, then still: roll_out.
  ImpactClassifier c(ImpactOutcomeOptions{}, geometry());
  const double dt = 1e-3 * ts();
  ASSERT_TRUE(feed(c, 0.0, 20 * ts(), dt, [](double t) {
    const double u = std::min(t / (4 * ts()), 1.0);
    ProjectileState s;
    s.t_s = t;
    const double depth = u < 0.5 ? 2 * u * kR : kR - (u - 0.5) * 1.6 * kR;
    s.x_m = u < 0.5 ? 0.0 : (u - 0.5) * 6 * kR;
    s.z_m = depth - kR;
    s.grain_contacts = 2;
    return s;
  }));
  EXPECT_EQ(c.verdict().outcome, Outcome::RollOut);
  // The window that ends the run starts within 0.02 R of the final point (its excursion bound).
  EXPECT_NEAR(c.verdict().final_depth_m, 0.2 * kR, 0.02 * kR);
  EXPECT_NEAR(c.verdict().final_x_m - c.verdict().x_at_max_depth_m, 3 * kR, 0.02 * kR);
}

}  // namespace
}  // namespace drft::dem
