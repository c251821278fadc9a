// Analytic two-body checks of the contact law and the integrator (LAMMPS
// unittest/granular analytic models, rewritten for 2D discs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dem_test_util.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {
namespace {

using testing::kRadius;
using testing::kRho;

TEST(HertzContact, PeakForceAndDurationMatchClosedForm) {
  const ContactParams params = testing::frictionless(DampingModel::None, 1.0);
  const ContactLaw law = make_contact_law(params);
  const double v = 2.0;  // relative approach speed [m/s]
  const double m = grain_mass(MassModel::Disc, kRho, kRadius, 1.0);
  const double m_eff = 0.5 * m, r_eff = 0.5 * kRadius;
  // Closed form: delta_max from energy balance, F_max = 4/3 E* sqrt(R) delta_max^1.5,
  // duration 2.9432 delta_max / v (= 2.868 (m^2/(R E^2 v))^(1/5)).
  const double delta_max =
      std::pow(15.0 * m_eff * v * v / (16.0 * law.e_eff_pa * std::sqrt(r_eff)), 0.4);
  const double f_max = 4.0 / 3.0 * law.e_eff_pa * std::sqrt(r_eff) * std::pow(delta_max, 1.5);
  const double t_c = hertz_contact_time_s(m_eff, r_eff, law.e_eff_pa, v);
  EXPECT_NEAR(t_c, 2.9432 * delta_max / v, 1e-3 * t_c);

  const double dt = t_c / 1000.0;
  Simulation s = testing::head_on(params, v, dt);
  double peak = 0.0;
  int steps_in_contact = 0;
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    s.step();
    const bool now = s.grain_contact_count() > 0;
    peak = std::max(peak, std::fabs(s.grains().fx_n[0]));
    if (now) { touched = true; ++steps_in_contact; }
    if (touched && !now) break;
  }
  EXPECT_NEAR(peak, f_max, 2e-3 * f_max);
  EXPECT_NEAR(steps_in_contact * dt, t_c, 3e-3 * t_c);
}

// A disc hits the floor obliquely and slides throughout the contact. With the
// measured normal restitution e, the impulse solution for a disc (I = k m r^2) is
//   dv_t = mu (1 + e) v_n,   omega = mu (1 + e) v_n / (k r).
// Tangential damping is off: with x_gamma_t > 0 the LAMMPS spring reset
// (xi = -(F_cap - F_damp)/k) stores a large opposite spring while the sliding
// speed is high, and the friction force then briefly reverses. A stiff contact
// keeps delta/r ~ 0.5 %, so the torque lever r - delta/2 is r within 0.25 %.
TEST(ObliqueImpact, GrossSlidingMatchesImpulseSolution) {
  ContactParams params;
  params.damping = DampingModel::Tsuji;
  params.restitution = 0.5;
  params.friction = 0.3;
  params.limit_damping = true;  // friction cap mu |F_n| with F_n >= 0, so sum |F_n| dt = m (1+e) v_n
  params.tangential_damping_ratio = 0.0;
  params.youngs_modulus_pa = 5e10;
  const double vn = 0.1, vt = 1.0;  // gross sliding needs vt > mu (1+e)(1+1/k) vn = 0.135
  Particles p = make_particles({0.0}, {-1.0001 * kRadius}, {kRadius}, MassModel::Disc, kRho, 0.5);
  p.vx_mps[0] = vt;
  p.vz_mps[0] = vn;  // down, toward the floor at z = 0
  BoxWalls walls = testing::no_walls();
  walls.has_floor = true;
  walls.floor_z_m = 0.0;
  const ContactLaw law = make_contact_law(params);
  SimulationOptions o;
  o.gravity_mps2 = 0.0;
  o.dt_s = shortest_contact_time_s(law, p, vn) / 500.0;
  Simulation s(std::move(p), law, walls, o);
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    s.step();
    const auto& g = s.grains();
    const bool now = g.z_m[0] + kRadius > 0.0;
    if (now) touched = true;
    if (touched && !now) break;
  }
  const auto& g = s.grains();
  const double e = -g.vz_mps[0] / vn;
  EXPECT_NEAR(e, 0.55, 0.03);  // limit_damping removes the attractive tail: e rises above 0.5
  const double dvt = vt - g.vx_mps[0];
  const double expected_dvt = 0.3 * (1.0 + e) * vn;
  EXPECT_NEAR(dvt, expected_dvt, 0.01 * expected_dvt);
  const double expected_omega = expected_dvt / (0.5 * kRadius);
  EXPECT_NEAR(g.omega_radps[0], expected_omega, 0.01 * expected_omega);
}

// Slip-to-roll on a plane under gravity: friction brings the disc to rolling
// with v = v0 / (1 + k), k = I / (m r^2), independent of mu.
double final_rolling_speed(double inertia_factor, double v0) {
  ContactParams params;
  params.friction = 0.4;
  params.youngs_modulus_pa = 1e8;
  const ContactLaw law = make_contact_law(params);
  const double m = grain_mass(MassModel::Disc, kRho, kRadius, 1.0);
  const double g = 9.81;
  const double delta_eq = std::pow(m * g / (4.0 / 3.0 * law.e_eff_pa * std::sqrt(kRadius)), 2.0 / 3.0);
  Particles p = make_particles({0.0}, {-(kRadius - delta_eq)}, {kRadius}, MassModel::Disc, kRho,
                               inertia_factor);
  p.vx_mps[0] = v0;
  BoxWalls walls = testing::no_walls();
  walls.has_floor = true;
  SimulationOptions o;
  o.gravity_mps2 = g;
  o.dt_s = shortest_contact_time_s(law, p, 0.1) / 50.0;
  Simulation s(std::move(p), law, walls, o);
  // Sliding lasts v0 k / ((1 + k) mu g) ~ 0.1 s; run 3x that, average the last part.
  const double t_end = 3.0 * v0 / (params.friction * g);
  double sum = 0.0;
  int count = 0;
  while (s.time_s() < t_end) {
    s.step();
    if (s.time_s() > 0.8 * t_end) { sum += s.grains().vx_mps[0]; ++count; }
  }
  return sum / count;
}

TEST(SlipToRoll, DiscReachesRollingSpeedV0Over1PlusK) {
  EXPECT_NEAR(final_rolling_speed(0.5, 0.5), 0.5 / 1.5, 0.005 * 0.5 / 1.5);
}

TEST(SlipToRoll, SphereInertiaGivesFiveSevenths) {
  EXPECT_NEAR(final_rolling_speed(0.4, 0.5), 0.5 / 1.4, 0.005 * 0.5 / 1.4);
}

TEST(FreeFall, VerletIsExactForConstantGravity) {
  Particles p = make_particles({0.1}, {-0.2}, {kRadius}, MassModel::Disc, kRho, 0.5);
  p.vx_mps[0] = 1.5;
  p.vz_mps[0] = -2.0;
  SimulationOptions o;
  o.gravity_mps2 = 9.81;
  o.dt_s = 1e-4;
  Simulation s(std::move(p), make_contact_law(ContactParams{}), testing::no_walls(), o);
  s.run_steps(5000);
  const double t = s.time_s();
  EXPECT_NEAR(t, 0.5, 1e-12);
  EXPECT_NEAR(s.grains().x_m[0], 0.1 + 1.5 * t, 1e-12);
  EXPECT_NEAR(s.grains().z_m[0], -0.2 - 2.0 * t + 0.5 * 9.81 * t * t, 1e-11);
  EXPECT_NEAR(s.grains().vz_mps[0], -2.0 + 9.81 * t, 1e-11);
}

}  // namespace
}  // namespace drft::dem
