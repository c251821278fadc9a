// The rigid disc projectile per unit out-of-plane length (docs/physics.md D7, D8).
#pragma once

#include <string>

namespace drft {

// Which projectile a medium's forces were measured for (docs/physics.md §1, "Projectile
// conventions"). The medium file's "projectile_convention"; absent = PerMetre.
enum class ProjectileConvention {
  PerMetre,         // "per_metre": forces per metre of out-of-plane thickness; a round projectile of
                    // density rho_p is the disc of mass per length rho_p pi R^2 [kg/m]
  SphereMonolayer,  // "sphere_monolayer": forces per monolayer of 2D spheres (LAMMPS sphere masses,
                    // the monolayer taken as unit thickness); the projectile's mass is the sphere's,
                    // 4/3 pi R^3 rho_p, numerically [kg per monolayer]
};

struct Projectile {
  double radius_m = 8.08e-3;             // R [m] (seed paper scale, docs/physics.md D2)
  double mass_per_length_kgpm = 0.5128;  // m [kg/m] = rho_p * pi * R^2 for rho_p = 2500 kg/m^3
  double inertia_factor = 0.5;           // k in I = k m R^2 (0.5 solid disc, 0.4 sphere)
  // The convention mass_per_length_kgpm is in: always the medium's once the config is read.
  ProjectileConvention mass_convention = ProjectileConvention::PerMetre;
  // How the mass was obtained (recorded in summaries as "projectile_mass"; docs/physics.md §1).
  double density_kgpm3 = 0.0;                    // > 0 when the mass came from projectile.density_kgpm3
  double given_mass_per_length_kgpm = 0.0;       // > 0 when projectile.mass_per_length_kgpm was given
  ProjectileConvention given_mass_convention = ProjectileConvention::PerMetre;  // of the given mass
  std::string mass_rule;                         // the formula applied, e.g. "4/3 pi R^3 density_kgpm3"
};

}  // namespace drft
