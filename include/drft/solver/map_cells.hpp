// The cells of a generic map (map.axes, docs/maps.md "Maps over any two config keys"): each cell
// is a `drft run` config, the map's base config with the panel's gravity and the two axis keys set
// (the --set machinery, apply_override), solved like `drft run` with the trajectory off.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_runner.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/map_spec.hpp"

namespace drft {

// The config of one cell: `x` for axes[0], `y` for axes[1], at panel `gravity_index`.
nlohmann::json generic_cell_config(const MapSpec& spec, std::size_t gravity_index, double x, double y);
// That config read like `drft run` (trajectory off). ConfigError naming the JSON path.
ImpactSpec generic_cell_spec(const MapSpec& spec, std::size_t gravity_index, double x, double y);
// Reads the four corner cells of every panel, so that a bad key or value fails (naming the JSON
// path and the cell) before any case runs.
void check_generic_cells(const MapSpec& spec);
// One cell solved per case: a fresh setup read from the cell's config.
EvaluatorFactory generic_evaluator_factory(const MapSpec& spec);

}  // namespace drft
