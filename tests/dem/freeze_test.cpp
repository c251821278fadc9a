// Frozen grains (simulation.hpp FreezeOptions): the bookkeeping is exact when nothing can freeze,
// frozen grains do not move, and an impact with freezing keeps the outcome and stays within a stated
// bound of the plain run's trajectory.
#include <gtest/gtest.h>

#include <cmath>

#include "drft/common/units.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/impact.hpp"

namespace drft::dem {
namespace {

constexpr double kD = 2.4e-3;

ContactLaw soft_law() {
  ContactParams p;
  p.youngs_modulus_pa = 1e7;
  return make_contact_law(p);
}

const Bed& tiny_bed() {
  static const Bed bed = [] {
    DepositSpec s;
    s.grain_count = 250;
    s.mean_diameter_m = kD;
    s.width_m = 24 * kD;
    s.seed = 3;
    s.settle.max_time_s = 1.0;
    s.settle.ke_fraction = 1e-6;  // quiet, so that most grains can freeze
    return build_bed(s, soft_law());
  }();
  return bed;
}

ImpactSpec impact(double froude, double angle_deg) {
  ImpactSpec s;
  s.projectile.radius_m = 5e-3;
  s.launch.froude = froude;
  s.launch.angle_rad = deg_to_rad(angle_deg);
  s.launch.x_m = 0.018;
  s.outcome.t_max_scaled = 12;
  s.sample_every_steps = 5;
  return s;
}

// With thresholds nothing can meet, the freezing code path (pair references, full steps, wake
// checks) must not change a single bit.
TEST(Freeze, NothingFrozenIsBitIdenticalToThePlainRun) {
  ImpactSpec plain = impact(10, 30), frz = plain;
  frz.freeze.enabled = true;
  frz.freeze.speed_scaled = 1e-300;
  frz.freeze.accel_over_g = 1e-300;
  const ImpactResult a = run_impact(tiny_bed(), soft_law(), plain), b = run_impact(tiny_bed(), soft_law(), frz);
  EXPECT_EQ(b.integrated_grain_steps, static_cast<double>(b.steps) * static_cast<double>(tiny_bed().grains.size()));
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    ASSERT_EQ(a.trajectory[k].x_m, b.trajectory[k].x_m) << k;
    ASSERT_EQ(a.trajectory[k].z_m, b.trajectory[k].z_m) << k;
    ASSERT_EQ(a.trajectory[k].omega_radps, b.trajectory[k].omega_radps) << k;
  }
}

// A bed left alone: frozen grains keep their positions exactly, and most of the quiet bed freezes.
TEST(Freeze, FrozenGrainsStayExactlyWhereTheyAre) {
  FreezeOptions f;
  f.enabled = true;
  const Bed& bed = tiny_bed();
  Simulation sim = make_simulation(bed, soft_law(), 2e-6, 0.0, f);
  sim.run_steps(200);
  const std::size_t frozen = sim.frozen_count();
  EXPECT_GT(frozen, bed.grains.size() / 2);
  std::vector<double> x(sim.grains().x_m), z(sim.grains().z_m);
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < bed.grains.size(); ++i) if (sim.frozen(i)) ids.push_back(i);
  sim.run_steps(5);  // within one check interval nothing that stays frozen can move
  for (const std::size_t i : ids) {
    if (!sim.frozen(i)) continue;
    EXPECT_EQ(sim.grains().x_m[i], x[i]) << i;
    EXPECT_EQ(sim.grains().z_m[i], z[i]) << i;
    EXPECT_EQ(sim.grains().vx_mps[i], 0.0) << i;
  }
  EXPECT_LT(sim.integrated_grain_steps(), static_cast<double>(sim.steps() * bed.grains.size()));
}

// A ricochet (short, robust) with freezing: the same outcome, the max depth within 2 % and the path
// within 0.15 R of the plain run. On this 250-grain bed freezing saves little
// (the impact stirs most of it); the bound is what it must hold. For scale: moving the launch point by
// 1e-6 grain diameters moves the plain path by 0.013 R here and by 0.15 R at Fr 12 / 45 deg.
TEST(Freeze, ARicochetKeepsItsOutcomeAndPath) {
  ImpactSpec plain = impact(12, 25), frz = plain;
  frz.freeze.enabled = true;
  const ImpactResult a = run_impact(tiny_bed(), soft_law(), plain), b = run_impact(tiny_bed(), soft_law(), frz);
  ASSERT_EQ(a.outcome, Outcome::Ricochet) << a.reason;
  EXPECT_EQ(b.outcome, a.outcome);
  EXPECT_LT(b.integrated_grain_steps, static_cast<double>(b.steps) * static_cast<double>(tiny_bed().grains.size()));
  const double R = plain.projectile.radius_m;
  EXPECT_NEAR(b.max_depth_m, a.max_depth_m, 0.02 * a.max_depth_m);
  const std::size_t n = std::min(a.trajectory.size(), b.trajectory.size());
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_NEAR(a.trajectory[k].x_m, b.trajectory[k].x_m, 0.15 * R) << k;
    ASSERT_NEAR(a.trajectory[k].z_m, b.trajectory[k].z_m, 0.15 * R) << k;
  }
}

// The awake zone: right after a full step no grain within the zone around a moving disc is frozen,
// while the far bed still freezes.
TEST(Freeze, TheAwakeZoneAroundADiscStaysAwake) {
  FreezeOptions f;
  f.enabled = true;
  f.body_margin_radii = 1.0;
  const Bed& bed = tiny_bed();
  Simulation sim = make_simulation(bed, soft_law(), 2e-6, 0.0, f);
  DiscBody disc;
  disc.radius_m = 5e-3;
  disc.mass_kg = 5e-4;  // about a slab of the grains' density and thickness
  disc.inertia_kgm2 = 0.5 * disc.mass_kg * disc.radius_m * disc.radius_m;
  disc.x_m = 0.018;
  disc.z_m = -disc.radius_m;  // resting on the surface, then pushed sideways
  disc.vx_mps = 0.2;
  const int k = sim.add_disc(disc);
  std::size_t checked = 0;
  for (int round = 0; round < 10; ++round) {
    sim.run_steps(f.check_every_steps);
    const DiscBody& b = sim.disc(k);
    for (std::size_t i = 0; i < bed.grains.size(); ++i) {
      const double dx = sim.grains().x_m[i] - b.x_m, dz = sim.grains().z_m[i] - b.z_m;
      const double reach = 1.8 * b.radius_m + sim.grains().radius_m[i];  // inside the zone by 0.2 R
      if (dx * dx + dz * dz >= reach * reach) continue;
      ++checked;
      EXPECT_FALSE(sim.frozen(i)) << "grain " << i << " at round " << round;
    }
  }
  EXPECT_GT(checked, 50u);
  EXPECT_GT(sim.frozen_count(), bed.grains.size() / 4);
}

}  // namespace
}  // namespace drft::dem
