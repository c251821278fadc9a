// Trajectory figures with cairo: panels of paths in (x/R, z/R) with z down (the surface z/R = 0
// drawn), each path a labelled series; optionally a second row of depth against scaled time.
// Used by `drft dem map` (collapse.png: one panel per chosen case, one series per gravity).
#pragma once

#include <string>
#include <vector>

#include "drft/dem/dem_output.hpp"

namespace drft::cli {

struct TrajectorySeries {
  std::string label;
  dem::ScaledPath path;  // the centre path, z down
};

struct TrajectoryPanel {
  std::string title;
  std::vector<TrajectorySeries> series;
};

// Written atomically; throws Error on failure. `columns` panels per row.
void write_trajectory_png(const std::string& path, const std::string& heading,
                          const std::vector<TrajectoryPanel>& panels, std::size_t columns);

}  // namespace drft::cli
