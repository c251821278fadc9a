#include "drft/dem/particles.hpp"

#include <algorithm>
#include <numeric>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::dem {

std::string to_string(MassModel m) {
  switch (m) {
    case MassModel::Slab: return "slab";
    case MassModel::Disc: return "disc";
    case MassModel::Sphere: return "sphere";
  }
  return "slab";
}

MassModel parse_mass_model(const std::string& s) {
  if (s == "sphere") return MassModel::Sphere;
  if (s == "disc") return MassModel::Disc;
  if (s == "slab") return MassModel::Slab;
  throw ConfigError("mass_model", "mass_model = \"" + s + "\": unknown choice; valid: slab, disc, sphere");
}

double grain_mass(MassModel model, double density, double r, double thickness_m) {
  switch (model) {
    case MassModel::Slab: return density * kPi * r * r * thickness_m;
    case MassModel::Disc: return density * kPi * r * r;
    case MassModel::Sphere: return density * 4.0 / 3.0 * kPi * r * r * r;
  }
  return density * kPi * r * r * thickness_m;
}

double per_metre_thickness(MassModel model, double thickness_m) {
  return model == MassModel::Slab ? thickness_m : 1.0;
}

const char* mass_convention(MassModel model) {
  return model == MassModel::Sphere ? "sphere_monolayer" : "per_metre";
}

void Particles::reserve(std::size_t n) {
  for (auto* v : {&x_m, &z_m, &vx_mps, &vz_mps, &omega_radps, &phi_rad, &radius_m, &mass_kg,
                  &inv_mass, &inv_inertia, &fx_n, &fz_n, &torque_nm}) {
    v->reserve(n);
  }
}

std::size_t Particles::add(double x, double z, double radius, double mass, double inertia_factor) {
  x_m.push_back(x);
  z_m.push_back(z);
  vx_mps.push_back(0.0);
  vz_mps.push_back(0.0);
  omega_radps.push_back(0.0);
  phi_rad.push_back(0.0);
  radius_m.push_back(radius);
  mass_kg.push_back(mass);
  inv_mass.push_back(1.0 / mass);
  inv_inertia.push_back(1.0 / (inertia_factor * mass * radius * radius));
  fx_n.push_back(0.0);
  fz_n.push_back(0.0);
  torque_nm.push_back(0.0);
  return x_m.size() - 1;
}

double Particles::max_radius() const {
  return radius_m.empty() ? 0.0 : *std::max_element(radius_m.begin(), radius_m.end());
}
double Particles::min_radius() const {
  return radius_m.empty() ? 0.0 : *std::min_element(radius_m.begin(), radius_m.end());
}
double Particles::mean_radius() const {
  if (radius_m.empty()) return 0.0;
  return std::accumulate(radius_m.begin(), radius_m.end(), 0.0) / static_cast<double>(radius_m.size());
}

double Particles::kinetic_energy_j() const {
  double ke = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    ke += 0.5 * mass_kg[i] * (vx_mps[i] * vx_mps[i] + vz_mps[i] * vz_mps[i]);
    ke += 0.5 * omega_radps[i] * omega_radps[i] / inv_inertia[i];
  }
  return ke;
}

Particles make_particles(const std::vector<double>& x, const std::vector<double>& z,
                         const std::vector<double>& radius, MassModel model, double density,
                         double inertia_factor, double thickness_m) {
  Particles p;
  p.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    p.add(x[i], z[i], radius[i], grain_mass(model, density, radius[i], thickness_m), inertia_factor);
  }
  return p;
}

std::vector<int> permute(Particles& p, const std::vector<int>& perm) {
  auto apply = [&perm](std::vector<double>& v) {
    std::vector<double> out(v.size());
    for (std::size_t k = 0; k < perm.size(); ++k) out[k] = v[static_cast<std::size_t>(perm[k])];
    v.swap(out);
  };
  for (auto* v : {&p.x_m, &p.z_m, &p.vx_mps, &p.vz_mps, &p.omega_radps, &p.phi_rad, &p.radius_m,
                  &p.mass_kg, &p.inv_mass, &p.inv_inertia, &p.fx_n, &p.fz_n, &p.torque_nm}) {
    apply(*v);
  }
  std::vector<int> old_to_new(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) old_to_new[static_cast<std::size_t>(perm[k])] = static_cast<int>(k);
  return old_to_new;
}

}  // namespace drft::dem
