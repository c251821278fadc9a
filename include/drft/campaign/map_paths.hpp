// Reduced trajectories of a map's cases, for the map explorer page (map.html).
//
// A map keeps the Froude-scaled path (t / sqrt(R/g), x / R, centre depth z / R) of every
// sampled case at reduced resolution: every cell for maps up to kFullPathCells cells per set,
// every s-th cell along both axes above that, and at most `max_points` points per path, so
// that the page stays small (docs/maps.md, "The explorer page").
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_grid.hpp"

namespace drft {

// Sampled cells per set of paths (one set per gravity and position, or one for a Froude-exact
// map) up to which every cell keeps its path.
inline constexpr std::size_t kFullPathCells = 20000;
// Sampled paths above kFullPathCells are thinned to at most this many.
inline constexpr std::size_t kMaxSubsampledPaths = 8000;
// Bytes the paths of one page may take (about 24 bytes a point).
inline constexpr double kPathBudgetBytes = 6e6;

struct PathPlan {
  std::size_t stride = 1;      // cells kept: angle index and Fr index both multiples of this
  std::size_t max_points = 0;  // points per path at most
  bool sampled(std::size_t angle, std::size_t froude) const { return angle % stride == 0 && froude % stride == 0; }
  // Index of a sampled cell among the sampled cells of one set (row-major, Fr fastest).
  std::size_t slot(std::size_t angle, std::size_t froude, std::size_t n_froude) const {
    return (angle / stride) * ((n_froude + stride - 1) / stride) + froude / stride;
  }
  std::size_t slots(std::size_t n_angle, std::size_t n_froude) const {
    return ((n_angle + stride - 1) / stride) * ((n_froude + stride - 1) / stride);
  }
};
// `sets`: how many paths each cell has (1 for a Froude-exact map; gravities x positions otherwise).
PathPlan path_plan(std::size_t n_angle, std::size_t n_froude, std::size_t sets);

struct CasePath {
  std::vector<double> t, x, z;     // t / sqrt(R/g), centre x / R, centre depth z / R (down)
  double t_max_depth = 0;          // when the lowest point was deepest
  double x_max_depth = 0;          // centre x / R then
  double max_depth = 0;            // lowest-point depth / R then
};

// At most max_points samples of a path, evenly spread in index, keeping the first and the last;
// values rounded to 1e-3. The max-depth point is taken from the input as given.
CasePath reduce_path(const CasePath& full, std::size_t max_points);
// The max-depth fields of a path from its own samples (DEM paths).
void set_max_depth_from_samples(CasePath& p);

// Paths of a map by (gravity, angle, Fr, position); filled concurrently by the workers.
class PathStore {
 public:
  using Key = std::tuple<std::size_t, std::size_t, std::size_t, std::size_t>;
  void put(const MapCase& c, CasePath path);
  const std::map<Key, CasePath>& paths() const { return paths_; }

 private:
  std::mutex mutex_;
  std::map<Key, CasePath> paths_;
};

// map_trajectories.json of a DRFT map: {"format", "stride", "max_points", "froude_exact", "paths":
// [[gravity, angle, froude, position, [t...], [x...], [z...], [t_md, x_md, depth_md]], ...]}.
nlohmann::json paths_to_json(const PathStore& store, const PathPlan& plan, bool froude_exact);
// Inverse of paths_to_json; throws ConfigError naming `source` for a malformed file.
void paths_from_json(const nlohmann::json& j, const std::string& source, PathStore& store, PathPlan& plan,
                     bool& froude_exact);

}  // namespace drft
