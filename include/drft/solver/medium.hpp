// A granular medium for the DRFT solver (docs/physics.md D4-D7).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/common/file_provenance.hpp"
#include "drft/solver/projectile.hpp"
#include "drft/solver/rft.hpp"

namespace drft {

class ConfigReader;

const char* to_string(ProjectileConvention c);
// "per_metre" | "sphere_monolayer"; std::nullopt for any other text.
std::optional<ProjectileConvention> projectile_convention_from_string(const std::string& s);
// Mass of a round projectile of radius R and density rho in convention c [kg/m, or kg per monolayer].
double projectile_mass(ProjectileConvention c, double radius_m, double density_kgpm3);
// The same projectile's mass converted from convention `from` to `to` (exact for a uniform round
// body: m_sphere = 4/3 R m_per_metre).
double convert_projectile_mass(double mass, ProjectileConvention from, ProjectileConvention to, double radius_m);

struct Medium {
  std::string name;
  AlphaModel alpha;                  // gravity-normalised alpha0(beta, gamma) [kg/m^3]
  double lambda = 1.0;               // inertial coefficient of the lambda rho v_n^2 term [-]
  // Speed-dependent lambda (`lambda_speed` in the file): lambda(u) = lambda (u / lambda_reference_froude)
  // ^ -lambda_exponent, u = v_n / sqrt(g R) the element's normal speed in Froude units; exponent 0
  // (the default) is the constant lambda. Froude-invariant, so Froude scaling stays exact.
  double lambda_exponent = 0.0;       // [-], in [0, 1]
  double lambda_reference_froude = 1.0;  // u at which lambda(u) = lambda [-]
  double bulk_density_kgpm3 = 2000;  // bulk density rho of the bed [kg/m^3]
  ProjectileConvention projectile_convention = ProjectileConvention::PerMetre;
  nlohmann::json provenance = nlohmann::json::object();  // where the numbers come from
  std::string source;                // file it was loaded from ("" when inline)
  std::optional<FileProvenance> file;  // path as given, absolute path, content hash (none when inline)

  // alpha0_z(0, pi/2): stress per depth per g on a horizontal plate pushed down [kg/m^3].
  double zeta0() const { return alpha.eval(0.0, 1.5707963267948966).z; }
};

// Read a medium object (the content of data/media/*.json). `reader` paths are used in messages.
Medium read_medium(ConfigReader& reader);
// Load a medium file; errors name the file and the JSON path.
Medium load_medium_file(const std::string& file);
// Resolve the config's "medium" value: a path (relative to config_dir, then to the
// data/media folder) or an inline object.
Medium resolve_medium(const nlohmann::json& value, const std::string& json_path, const std::string& config_dir);
// The medium as JSON (round-trips through read_medium). Holds no file path: a medium moved or
// renamed echoes the same (map fingerprints do not depend on where the file lives).
nlohmann::json medium_to_json(const Medium& m);
// The file the medium came from, for summaries: {"path_given", "path_absolute", "content_fnv1a64"},
// or null for an inline medium.
nlohmann::json medium_file_json(const Medium& m);

}  // namespace drft
