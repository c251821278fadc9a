// Cell-by-cell comparison of two behaviour maps on one grid (`drft compare`, docs/validation.md):
// a reference map (the DEM's: each cell the agreed outcome of its positions, or mixed) and a
// prediction (the DRFT's). Agreement counts the cells decided in both (ricochet, roll-out or
// full-stop); the reference's mixed, unresolved and failed cells are counted apart. For cells
// classified alike: the ratio prediction / reference of max depth, and for ricochets of the exit
// Froude number, and the difference of exit angles.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_row.hpp"

namespace drft {

// One cell of a map (NaN for a quantity that is absent: exit of a non-ricochet).
struct CompareCell {
  double gravity_mps2 = 0.0, froude = 0.0, angle_deg = 0.0;
  CellCode code = CellCode::Unknown;
  double depth_over_radius = 0.0;  // the mean over the positions agreeing with the cell's outcome
  double exit_froude = 0.0;        // ricochets: exit speed / sqrt(g R), mean over positions
  double exit_angle_deg = 0.0;     // ricochets: exit angle above the horizontal, mean over positions
};

// The cells of a map from its cases: cases of one (gravity, Fr, angle) are the positions of a cell,
// combined by combine_repeats; quantities are averaged over the positions whose code is the cell's.
std::vector<CompareCell> cells_from_cases(const std::vector<CompareCell>& cases);

struct MapComparison {
  std::vector<CompareCell> reference, prediction;  // matched cells, in the reference's order
  std::size_t unmatched = 0;                        // reference cells with no prediction cell
  nlohmann::json summary;                           // counts, agreement, confusion, ratios (per gravity, all)
};

// Whether two axis values (gravity, Fr or angle) are the same cell's: equal to 1e-6 relative.
bool same_axis_value(double a, double b);

// Cells match when gravity, Fr and angle agree to 1e-6 relative (same_axis_value). ConfigError when none does.
MapComparison compare_maps(const std::vector<CompareCell>& reference, const std::vector<CompareCell>& prediction);

}  // namespace drft
