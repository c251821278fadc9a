// The rigid disc projectile per unit out-of-plane length (docs/physics.md D7, D8).
#pragma once

namespace drft {

struct Projectile {
  double radius_m = 8.08e-3;             // R [m] (seed paper scale, docs/physics.md D2)
  double mass_per_length_kgpm = 0.5128;  // m [kg/m] = rho_p * pi * R^2 for rho_p = 2500 kg/m^3
  double inertia_factor = 0.5;           // k in I = k m R^2 (0.5 solid disc, 0.4 sphere)
};

}  // namespace drft
