// Behaviour-map specification: the grid (Fr x angle x gravities), refinement,
// the impact setup shared with `drft run`, and test-only debug hooks.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_axes.hpp"
#include "drft/campaign/map_builder.hpp"
#include "drft/solver/impact.hpp"

namespace drft {

// The axes (gravities, Fr, angle: map_axes.hpp) and what the DRFT adds.
struct MapSpec : MapAxes {
  RefineOptions refine;
  MapDebugOptions debug;
  ImpactSpec base;                      // projectile, medium, solver, outcome (launch unused)
  // A generic map (map.axes): every cell's config is cell_base (the config without map and
  // gravity) with gravity = gravity_values[panel] and the two axis keys set (map_cells.hpp).
  nlohmann::json cell_base;
  std::vector<nlohmann::json> gravity_values;  // each panel's gravity as given ("moon", 3.7)
  std::string config_dir;                      // resolves a relative medium path of a cell
};

// Read a whole `drft map` config. `force` lifts the 1e7-cell limit. Errors are ConfigError naming the path.
MapSpec read_map_config(const nlohmann::json& root, const std::string& config_dir, bool force);

// The resolved configuration (defaults filled in), as echoed in map.json. `with_debug` adds map.debug.
nlohmann::json map_spec_to_json(const MapSpec& spec, bool with_debug = true);

}  // namespace drft
