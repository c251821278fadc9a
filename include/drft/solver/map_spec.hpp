// Behaviour-map specification: the grid (Fr x angle x gravities), refinement,
// the impact setup shared with `drft run`, and test-only debug hooks.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/solver/impact.hpp"

namespace drft {

// Evenly spaced values min..max (count >= 1; count 1 gives {min}).
struct AxisSpec {
  double min = 0;
  double max = 0;
  long count = 1;
};
std::vector<double> axis_values(const AxisSpec& axis);

enum class RefineMode { Full, Adaptive };
std::string to_string(RefineMode m);  // "full", "adaptive"

struct RefineOptions {
  RefineMode mode = RefineMode::Full;
  long coarse_step = 8;  // adaptive: spacing of the first lattice in grid cells (power of 2)
};

// Test-only hooks (map.debug): documented in docs/maps.md, never used in production configs.
struct MapDebugOptions {
  std::vector<std::array<long, 3>> fail_cells;  // [gravity index, angle index, froude index]: solve throws
  double delay_ms = 0;                          // sleep before each solve (lets tests kill a run mid-way)
};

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

inline constexpr double kMaxCellsWithoutForce = 1e7;

// Read a whole `drft map` config. `force` lifts the 1e7-cell limit. Errors are ConfigError naming the path.
MapSpec read_map_config(const nlohmann::json& root, const std::string& config_dir, bool force);

// The resolved configuration (defaults filled in), as echoed in map.json. `with_debug` adds map.debug.
nlohmann::json map_spec_to_json(const MapSpec& spec, bool with_debug = true);

}  // namespace drft
