// A granular medium for the DRFT solver (docs/physics.md D4-D7).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "drft/solver/rft.hpp"

namespace drft {

class ConfigReader;

struct Medium {
  std::string name;
  AlphaModel alpha;                  // gravity-normalised alpha0(beta, gamma) [kg/m^3]
  double lambda = 1.0;               // inertial coefficient of the lambda rho v_n^2 term [-]
  double bulk_density_kgpm3 = 2000;  // bulk density rho of the bed [kg/m^3]
  nlohmann::json provenance = nlohmann::json::object();  // where the numbers come from
  std::string source;                // file it was loaded from ("" when inline)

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
// The medium as JSON (round-trips through read_medium).
nlohmann::json medium_to_json(const Medium& m);

}  // namespace drft
