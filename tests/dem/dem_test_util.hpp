// Small builders shared by the DEM tests: tiny systems with closed-form answers.
#pragma once

#include <cmath>

#include "drft/dem/contact_law.hpp"
#include "drft/dem/particles.hpp"
#include "drft/dem/simulation.hpp"
#include "drft/dem/walls.hpp"

namespace drft::dem::testing {

inline constexpr double kRho = 2500.0;     // [kg/m^3]
inline constexpr double kRadius = 1e-3;    // [m]

inline ContactParams frictionless(DampingModel damping, double e) {
  ContactParams p;
  p.damping = damping;
  p.restitution = e;
  p.tangential = TangentialModel::None;
  p.youngs_modulus_pa = 1e8;
  return p;
}

inline BoxWalls no_walls() {
  BoxWalls w;
  w.has_floor = false;
  w.has_sides = false;
  return w;
}

// Two equal discs on the x axis approaching each other at +-v/2 (relative speed v).
inline Simulation head_on(const ContactParams& params, double v_rel, double dt) {
  Particles p = make_particles({-1.001 * kRadius, 1.001 * kRadius}, {0.0, 0.0}, {kRadius, kRadius},
                               MassModel::Disc, kRho, 0.5);
  p.vx_mps = {0.5 * v_rel, -0.5 * v_rel};
  SimulationOptions o;
  o.gravity_mps2 = 0.0;
  o.dt_s = dt;
  return Simulation(std::move(p), make_contact_law(params), no_walls(), o);
}

// Run until the two discs separate; returns the number of contact steps.
inline int run_until_separated(Simulation& s, int max_steps = 200000) {
  int contact_steps = 0;
  bool touched = false;
  for (int k = 0; k < max_steps; ++k) {
    s.step();
    const bool now = s.grain_contact_count() > 0;
    if (now) {
      touched = true;
      ++contact_steps;
    }
    if (touched && !now) break;
  }
  return contact_steps;
}

}  // namespace drft::dem::testing
