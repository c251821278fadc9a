// Behaviour-map specification: the grid (Fr x angle x gravities), refinement,
// the impact setup shared with `drft run`, and test-only debug hooks.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_debug.hpp"
#include "drft/campaign/map_grid.hpp"
#include "drft/solver/impact.hpp"

namespace drft {

struct MapSpec {
  std::vector<double> gravities_mps2;   // one map panel per entry [m/s^2]
  std::vector<std::string> gravity_labels;  // preset name or "" for a number
  AxisSpec froude;                      // Fr axis (x)
  AxisSpec angle_deg;                   // launch-angle axis (y) [deg]
  // When the Fr axis was given as launch speeds: the speeds [m/s] hold at this gravity and are
  // converted to Fr with it, so every gravity maps the same Fr grid (0 when given as froude).
  double speed_reference_gravity_mps2 = 0;
  AxisSpec speed_mps;                   // as given (only when speed_reference_gravity_mps2 > 0)
  RefineOptions refine;
  MapDebugOptions debug;
  ImpactSpec base;                      // projectile, medium, solver, outcome (launch unused)
};

// The grid of a spec: its gravities, Fr axis and angle axis.
MapGrid map_grid(const MapSpec& spec);

inline constexpr double kMaxCellsWithoutForce = 1e7;

// Read a whole `drft map` config. `force` lifts the 1e7-cell limit. Errors are ConfigError naming the path.
MapSpec read_map_config(const nlohmann::json& root, const std::string& config_dir, bool force);

// The resolved configuration (defaults filled in), as echoed in map.json. `with_debug` adds map.debug.
nlohmann::json map_spec_to_json(const MapSpec& spec, bool with_debug = true);

}  // namespace drft
