// The grid part of a map config, shared by `drft map` (DRFT) and `drft dem map` (DEM):
// the gravities (one panel each), the Froude axis (given as Fr, or as launch speeds at a
// reference gravity that are converted to Fr with it), the launch-angle axis, and the
// test-only debug hooks.
//
//   "gravity": "earth" | 1.62 | ["earth", "moon", ...]
//   "map": { "froude": {min, max, count} | "speed_mps": {min, max, count, reference_gravity},
//            "angle_deg": {min, max, count}, "debug": {...} }
// or, for `drft map` only, any two numeric config keys (generic axes, docs/maps.md):
//   "map": { "axes": [{"key": "medium.lambda", min, max, count}, {"key": "launch.froude", ...}], ... }
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_debug.hpp"
#include "drft/campaign/map_grid.hpp"
#include "drft/common/config_reader.hpp"

namespace drft {

// One axis of a generic map: a numeric config key and its values.
struct GenericAxis {
  std::string key;  // dotted config path, e.g. "medium.lambda"
  AxisSpec range;
};

// The unit of a config key from its name: *_m -> "m", *_deg -> "deg", *_mps -> "m/s", *_mps2 and
// gravity -> "m/s^2", *_kgpm3 -> "kg/m^3", *_s -> "s", froude -> "-", else "" (none known).
std::string key_unit(const std::string& key);
// "medium.lambda", "projectile.radius_m  [m]": the key and its unit, for axis labels.
std::string key_label(const std::string& key);

struct MapAxes {
  std::vector<double> gravities_mps2;       // one map panel per entry [m/s^2]
  std::vector<std::string> gravity_labels;  // preset name or "" for a number
  AxisSpec froude;                          // Fr axis (x)
  AxisSpec angle_deg;                       // launch-angle axis (y) [deg]
  // When the Fr axis was given as launch speeds: the speeds [m/s] hold at this gravity and are
  // converted to Fr with it, so every gravity maps the same Fr grid (0 when given as froude).
  double speed_reference_gravity_mps2 = 0;
  AxisSpec speed_mps;                       // as given (only when speed_reference_gravity_mps2 > 0)
  // A generic map (map.axes): generic[0] is the x axis (held in `froude`), generic[1] the y axis
  // (held in `angle_deg`); the grid's "Fr" and "angle" slots then hold these keys' values.
  std::vector<GenericAxis> generic;
  bool is_generic() const { return !generic.empty(); }
};

// `gravity` (absent: Earth) into axes.gravities_mps2 / gravity_labels.
void read_map_gravities(const Json* gravity, MapAxes& axes);
// map.froude | map.speed_mps (converted with the projectile radius) and map.angle_deg.
void read_map_axes(ConfigReader& map, double radius_m, MapAxes& axes);
// map.axes: two {key, min, max, count} objects (drft map only). Sets axes.generic and, for the grid,
// axes.froude (x) and axes.angle_deg (y). The keys are checked by building cells (map_spec.cpp).
void read_generic_axes(ConfigReader& map, MapAxes& axes);
// map.debug (test-only hooks).
MapDebugOptions read_map_debug(ConfigReader& debug);

// Cells (angles x Fr x gravities) above this need --force.
inline constexpr double kMaxCellsWithoutForce = 1e7;
// Cells above this are refused even with --force (files and memory grow with the cell count).
inline constexpr double kMaxCells = 1e9;
void check_cell_limit(const MapAxes& axes, bool force);

MapGrid map_grid(const MapAxes& axes);

// The axes as echoed in map.json ("froude", "angle_deg", and "speed_mps" when given so; "axes" with
// each key's unit for a generic map).
Json map_axes_to_json(const MapAxes& axes);
Json axis_to_json(const AxisSpec& axis);

}  // namespace drft
