// Grains as structure-of-arrays: 2D discs in the (x, z) plane, z DEPTH positive down.
//
// Mass conventions (docs/physics.md, decision D16):
//   slab   (default): a disc is a slab of thickness t (default: the bed's mean grain
//          diameter) of the real density, m = rho pi r^2 t [kg]. Contact forces are the
//          Hertz forces of that slab; quantities handed to calibration or compared with
//          the DRFT are per metre of thickness (divided by t).
//   disc : unit thickness, m = rho pi r^2 (1 m) [kg per metre] (the former D7 convention).
//   sphere: LAMMPS 2D spheres, m = rho 4/3 pi r^3 (usually with k = 0.4); per-metre
//          quantities treat the monolayer as unit thickness.
// I = k m r^2 with k = 0.5 (solid disc, D8) unless chosen otherwise.
//
// Storage index == stable id (0..N-1): the engine never reorders a running
// system; beds are sorted spatially once, when they are saved.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace drft::dem {

enum class MassModel { Slab, Disc, Sphere };
std::string to_string(MassModel m);                // "slab" | "disc" | "sphere"
MassModel parse_mass_model(const std::string& s);  // the same names; ConfigError for any other

// Mass of one grain [kg]: rho pi r^2 t (slab), rho pi r^2 (1 m) (disc), rho 4/3 pi r^3 (sphere).
// `thickness_m` is used by the slab model only.
double grain_mass(MassModel model, double density_kgpm3, double radius_m, double thickness_m);

// The thickness that turns a body's force or mass into a per-metre quantity [m]: t for the
// slab model, 1 m for disc and sphere.
double per_metre_thickness(MassModel model, double thickness_m);
// The DRFT projectile convention of per-metre quantities under this mass model (docs/physics.md §1):
// "sphere_monolayer" for sphere masses, "per_metre" for slab and disc masses.
const char* mass_convention(MassModel model);

struct Particles {
  std::vector<double> x_m, z_m;          // centre [m]
  std::vector<double> vx_mps, vz_mps;    // velocity [m/s]
  std::vector<double> omega_radps;       // spin about the out-of-plane axis, d(phi)/dt [rad/s]
  std::vector<double> phi_rad;           // orientation [rad]
  std::vector<double> radius_m;          // [m]
  std::vector<double> mass_kg;           // [kg] (of the slab, disc or sphere: see the mass conventions)
  std::vector<double> inv_mass;          // 1/m
  std::vector<double> inv_inertia;       // 1/I
  std::vector<double> fx_n, fz_n;        // contact force of the current step [N]
  std::vector<double> torque_nm;         // contact torque [N m]

  std::size_t size() const { return x_m.size(); }
  void reserve(std::size_t n);
  // Append a grain at rest; returns its id.
  std::size_t add(double x, double z, double radius, double mass, double inertia_factor);
  double max_radius() const;
  double min_radius() const;
  double mean_radius() const;
  double kinetic_energy_j() const;  // translational + rotational
};

// Build grains with the given radii and positions (all at rest).
Particles make_particles(const std::vector<double>& x, const std::vector<double>& z,
                         const std::vector<double>& radius, MassModel model,
                         double density_kgpm3, double inertia_factor, double thickness_m = 1.0);

// Reorder grains (perm[k] = old index of new grain k). Returns old->new map.
std::vector<int> permute(Particles& p, const std::vector<int>& perm);

}  // namespace drft::dem
