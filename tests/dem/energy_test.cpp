// Without damping and friction the Hertz system is Hamiltonian: kinetic +
// gravitational + elastic energy (2/5 F delta = 8/15 E* sqrt(R) delta^2.5 per
// contact) must stay constant. Velocity Verlet is symplectic, so the error
// stays bounded (no drift) and scales as dt^2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dem_test_util.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {
namespace {

double hertz_energy(const ContactLaw& law, double r_eff, double delta) {
  return 8.0 / 15.0 * law.e_eff_pa * std::sqrt(r_eff) * std::pow(delta, 2.5);
}

double total_energy(const Simulation& s) {
  const Particles& p = s.grains();
  const ContactLaw& law = s.law();
  const BoxWalls& w = s.walls();
  double e = p.kinetic_energy_j();
  for (std::size_t i = 0; i < p.size(); ++i) {
    e -= p.mass_kg[i] * s.gravity_mps2() * p.z_m[i];  // z is depth: potential -m g z
    const double r = p.radius_m[i];
    for (double d : {p.z_m[i] + r - w.floor_z_m, w.left_x_m - (p.x_m[i] - r), p.x_m[i] + r - w.right_x_m}) {
      if (d > 0.0) e += hertz_energy(law, r, d);
    }
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d = p.radius_m[i] + p.radius_m[j] - std::hypot(p.x_m[i] - p.x_m[j], p.z_m[i] - p.z_m[j]);
      if (d > 0.0) e += hertz_energy(law, p.radius_m[i] * p.radius_m[j] / (p.radius_m[i] + p.radius_m[j]), d);
    }
  }
  return e;
}

TEST(EnergyConservation, UndampedFrictionlessBoxConservesEnergyTo1e6) {
  const ContactParams params = testing::frictionless(DampingModel::None, 1.0);
  const ContactLaw law = make_contact_law(params);
  const double r = testing::kRadius;
  // Six discs of three sizes in a 12 r wide box, thrown in different directions.
  Particles p = make_particles({2 * r, 5 * r, 8 * r, 3 * r, 6.5 * r, 9.5 * r},
                               {-1.2 * r, -1.5 * r, -1.1 * r, -4 * r, -4.5 * r, -3.8 * r},
                               {r, 0.8 * r, 1.1 * r, 0.9 * r, r, 0.85 * r}, MassModel::Disc,
                               testing::kRho, 0.5);
  p.vx_mps = {0.4, -0.3, 0.2, -0.5, 0.3, 0.1};
  p.vz_mps = {0.1, 0.3, -0.2, 0.4, -0.1, 0.5};
  BoxWalls walls;
  walls.floor_z_m = 0.0;
  walls.left_x_m = 0.0;
  walls.right_x_m = 12 * r;
  SimulationOptions o;
  o.gravity_mps2 = 9.81;
  o.dt_s = shortest_contact_time_s(law, p, 1.0) / 800.0;
  Simulation s(std::move(p), law, walls, o);
  const double e0 = total_energy(s);
  double worst = 0.0;
  std::size_t contact_steps = 0;
  for (int k = 0; k < 10000; ++k) {
    s.step();
    worst = std::max(worst, std::fabs(total_energy(s) - e0) / e0);
    contact_steps += s.grain_contact_count();
  }
  std::printf("max relative energy error over 1e4 steps: %.3e (dt = %.3g s, %zu pair-contact steps)\n",
              worst, s.dt_s(), contact_steps);
  EXPECT_GT(contact_steps, 100u);  // the test must exercise contacts
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace drft::dem
