// What a finished map says: area fractions, roll-out/ricochet ratio, cross-gravity
// agreement, boundary intercepts on the map edges and region centroids.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_grid.hpp"
#include "drft/campaign/map_row.hpp"

namespace drft {

// A change of outcome between two neighbouring grid points along a map edge.
struct EdgeTransition {
  double at = 0;          // midpoint of the two points (Fr or deg)
  double lo = 0, hi = 0;  // the two points
  CellCode from = CellCode::Unknown, to = CellCode::Unknown;
};

struct RegionCentroid {
  double froude = 0;
  double angle_deg = 0;
};

struct GravityStats {
  double gravity_mps2 = 0;
  std::array<std::uint64_t, kCellCodeCount> counts{};  // by CellCode
  std::array<double, kCellCodeCount> fractions{};      // counts / cells
  double roll_out_to_ricochet = 0;  // area(roll-out) / area(ricochet) (NaN without ricochets)
  double roll_out_share = 0;        // area(roll-out) / (area(roll-out) + area(ricochet))
  // Along the lowest angle, scanning Fr upward: where full-stop first gives way.
  std::optional<EdgeTransition> full_stop_end_at_min_angle;
  // Along the highest Fr, scanning the angle upward: where ricochet first gives way.
  std::optional<EdgeTransition> ricochet_end_at_max_froude;
  std::vector<EdgeTransition> along_min_angle;   // every change of outcome on that edge
  std::vector<EdgeTransition> along_max_froude;
  std::array<std::optional<RegionCentroid>, 3> centroids;  // ricochet, roll-out, full-stop
};

struct MapStats {
  std::vector<GravityStats> gravities;
  double agreement_all = 1;                   // fraction of (Fr, angle) cells equal at every gravity
  std::vector<std::vector<double>> agreement;  // pairwise fractions
};

MapStats compute_map_stats(const MapGrid& grid, const std::vector<CellCode>& codes);
nlohmann::json map_stats_to_json(const MapStats& stats, const std::vector<std::string>& labels);

}  // namespace drft
