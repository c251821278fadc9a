// Grains as structure-of-arrays: 2D discs in the (x, z) plane, z DEPTH positive down.
//
// Mass convention (physics.md D7): a disc is a slab of unit out-of-plane thickness,
// m = rho * pi * r^2 * (1 m)  [kg, i.e. kg per metre of thickness], I = k m r^2 with
// k = 0.5 (solid disc, D8) unless chosen otherwise. The `sphere` convention
// (LAMMPS 2D: m = rho 4/3 pi r^3, usually with k = 0.4) is selectable for parity
// with LAMMPS inputs.
//
// Storage index == stable id (0..N-1): the engine never reorders a running
// system; beds are sorted spatially once, when they are saved.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace drft::dem {

enum class MassModel { Disc, Sphere };
std::string to_string(MassModel m);
MassModel parse_mass_model(const std::string& s);  // "disc" | "sphere" (caller validates)

// Mass of one grain [kg per metre of thickness for Disc, kg for Sphere].
double grain_mass(MassModel model, double density_kgpm3, double radius_m);

struct Particles {
  std::vector<double> x_m, z_m;          // centre [m]
  std::vector<double> vx_mps, vz_mps;    // velocity [m/s]
  std::vector<double> omega_radps;       // spin about the out-of-plane axis, d(phi)/dt [rad/s]
  std::vector<double> phi_rad;           // orientation [rad]
  std::vector<double> radius_m;          // [m]
  std::vector<double> mass_kg;           // [kg] (per metre of thickness for discs)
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
                         double density_kgpm3, double inertia_factor);

// Reorder grains (perm[k] = old index of new grain k). Returns old->new map.
std::vector<int> permute(Particles& p, const std::vector<int>& perm);

}  // namespace drft::dem
