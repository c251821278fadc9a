// Trajectory figures with cairo: panels of paths in (x/R, z/R) with z down (the surface z/R = 0
// drawn), each path a labelled series; or panels of centre depth z/R against scaled time.
// Used by `drft dem map` (collapse.png: one panel per chosen case, one series per gravity) and by
// `drft plot` (one path panel and one depth panel, one series per run directory).
#pragma once

#include <string>
#include <vector>

#include "drft/dem/dem_output.hpp"

namespace drft::cli {

struct TrajectorySeries {
  std::string label;
  dem::ScaledPath path;  // the centre path, z down
};

// Legends of overlaid runs: `labels` when given (one per series), else each series keeps its label
// (the run's gravity) prefixed by its run's name (`names`) when another series has the same label.
void label_series(std::vector<TrajectorySeries>& series, const std::vector<std::string>& names,
                  const std::vector<std::string>& labels);

// Path: x/R across, z/R down, equal aspect. DepthTime: t / sqrt(R/g) across, centre z/R down.
enum class PanelKind { Path, DepthTime };

struct TrajectoryPanel {
  std::string title;
  std::vector<TrajectorySeries> series;
  PanelKind kind = PanelKind::Path;
};

enum class PictureFormat { Png, Svg };

// Size of the picture of `panels` panels laid out `columns` to a row [px].
void trajectory_picture_size(std::size_t panels, std::size_t columns, int& width, int& height);

// Written atomically; throws Error on failure. `columns` panels per row.
void write_trajectory_picture(const std::string& path, PictureFormat format, const std::string& heading,
                              const std::vector<TrajectoryPanel>& panels, std::size_t columns);
void write_trajectory_png(const std::string& path, const std::string& heading,
                          const std::vector<TrajectoryPanel>& panels, std::size_t columns);

}  // namespace drft::cli
