// Reading the impact sections of a JSON config (README.md, Configuration). All
// validation happens here; errors name the JSON path, the value and the rule.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "drft/solver/impact.hpp"

namespace drft {

class ConfigReader;

// projectile { radius_m, density_kgpm3 | mass_per_length_kgpm [+ mass_convention], inertia_factor }.
// The mass ends up in the medium's projectile_convention: a density is turned into that convention's
// mass, a mass in another declared convention is converted, a bare mass with a sphere_monolayer
// medium is refused (ConfigError naming projectile.mass_per_length_kgpm and the key to set).
Projectile read_projectile(ConfigReader& r, const Medium& medium);
SolverOptions read_solver_options(ConfigReader& r);  // solver { method, rtol, atol_scaled, ... integration {...} }
OutcomeOptions read_outcome_options(ConfigReader& r);
OutputOptions read_output_options(ConfigReader& r);
// launch { froude | speed_mps, angle_deg, height_over_radius, spin_radps }; speeds need g and R.
LaunchSpec read_launch(ConfigReader& r, double gravity_mps2, double radius_m);

// output.max_rows against t_max_scaled / sample_every_scaled (ConfigError, exit 2).
void check_trajectory_rows(const ImpactSpec& spec);

// The whole `drft run` config. `config_dir` resolves a relative medium path.
ImpactSpec read_impact_config(const nlohmann::json& root, const std::string& config_dir);

// The resolved configuration (every default filled in), as echoed in outputs.
nlohmann::json projectile_to_json(const Projectile& p);
// How the mass was obtained: {"mass_per_length_kgpm", "mass_convention", "medium_projectile_convention",
// "rule", "density_kgpm3", "given_mass_per_length_kgpm", "given_mass_convention"} (null where not given).
nlohmann::json projectile_mass_json(const Projectile& p, const Medium& medium);
nlohmann::json solver_options_to_json(const SolverOptions& s);
nlohmann::json outcome_options_to_json(const OutcomeOptions& o);
nlohmann::json impact_spec_to_json(const ImpactSpec& spec);

}  // namespace drft
