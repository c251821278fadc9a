// The LAMMPS equivalents of drft's contact law and integrator settings (docs/dem.md,
// "LAMMPS bridge"): the `pair_style granular` model arguments, the `fix wall/gran` model
// arguments, and the `fix nve/sphere` inertia option. Pure functions of the parameters;
// an option with no LAMMPS equivalent is a ConfigError naming its JSON path.
//
// Two LAMMPS conventions are targeted:
//   2021  the 29 Sep 2021 release (Debian `lammps`): Tsuji damping without the sqrt(2), and
//         granular walls whose Hertz modulus is mixed as E/(2(1 - nu)) instead of the pair's
//         E/(2(1 - nu^2));
//   2026  releases with the granular fixes of 2026 (Tsuji with the sqrt(2), walls mixed as pairs).
// Every drft damping of the Tsuji form (eta_n = c sqrt(m_eff F_ne/delta): tsuji, tsuji_legacy,
// coeff_restitution) is written as LAMMPS `damping tsuji` with the restitution e' whose
// Marshall coefficient gives the same c in the target release, so forces agree to round-off.
#pragma once

#include <string>

#include "drft/dem/contact_law.hpp"

namespace drft::dem {

enum class LammpsRelease { Stable2021, Granular2026 };
std::string to_string(LammpsRelease r);                 // "2021" | "2026"
LammpsRelease parse_lammps_release(const std::string& s);  // throws ConfigError (path "--lammps-release")

// The restitution e' in [0, 1] with tsuji_alpha(e') == alpha (bisection to round-off);
// a negative value when alpha lies outside tsuji_alpha's range [alpha(1), alpha(0)].
double restitution_for_tsuji_alpha(double alpha);

// Model arguments of `pair_coeff * * ...` (normal, damping, tangential, rolling, limit_damping).
std::string lammps_pair_model(const ContactParams& p, LammpsRelease release);
// Model arguments of `fix ID group wall/gran granular ... xplane|yplane ...`: the same law with
// the wall modulus corrected for the release's wall mixing, so that a grain-wall contact has
// drft's E_eff and G_eff (a wall is the grain material of infinite radius and mass).
std::string lammps_wall_model(const ContactParams& p, LammpsRelease release);

// " disc" for I = 0.5 m r^2, "" for 0.4 (the two inertias of fix nve/sphere); any other factor
// is a ConfigError naming `path`.
std::string nve_sphere_inertia_option(double inertia_factor, const std::string& path);

// The volumetric density that makes a LAMMPS atom_style sphere atom of radius r (mass
// 4/3 pi r^3 rho, also in 2D) weigh `mass_kg`.
double lammps_sphere_density(double mass_kg, double radius_m);

// A number as LAMMPS reads it back exactly (%.17g).
std::string lammps_number(double v);

}  // namespace drft::dem
