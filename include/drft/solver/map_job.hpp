// One DRFT behaviour map as a job, shared by `drft map` and the Python module: the grid, the
// checkpoint (resume), map.csv streamed as cases finish, the case evaluators, the build over a
// CaseRunner, and map.json. Pictures, the explorer page, MPI and printing stay in the interfaces.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_checkpoint.hpp"
#include "drft/campaign/map_csv.hpp"
#include "drft/campaign/map_grid.hpp"
#include "drft/campaign/map_paths.hpp"
#include "drft/campaign/map_runner.hpp"
#include "drft/campaign/map_stats.hpp"
#include "drft/solver/map_spec.hpp"

namespace drft {

struct MapJobOptions {
  std::string out_dir;   // map.checkpoint, map.csv, map.json go here; empty: no files at all
  bool resume = false;   // continue from out_dir/map.checkpoint
  bool writer = true;    // this process writes the files (false on the other MPI ranks)
  // Progress: a batch of `count` cases starts ("map" or "level N"), and each case finishes.
  std::function<void(const std::string& label, std::size_t count)> batch_started;
  std::function<void()> case_finished;
  RowCallback row_seen;  // every cell once, in grid order, as map.csv gets it (may be empty)
};

class MapJob {
 public:
  // Makes the grid; with an out_dir (writer), creates it, drops stale temporaries, reads the
  // checkpoint when resuming and opens the checkpoint and map.csv writers.
  MapJob(const MapSpec& spec, MapJobOptions options);
  ~MapJob();
  MapJob(const MapJob&) = delete;
  MapJob& operator=(const MapJob&) = delete;

  const MapSpec& spec() const { return spec_; }
  const MapGrid& grid() const { return grid_; }

  // The production evaluators (with the config's debug hooks); `paths` (may be null) collects the
  // reduced paths of the first gravity for the explorer page (a Fr x angle map only).
  EvaluatorFactory evaluator_factory(PathStore* paths = nullptr, const PathPlan& plan = {}) const;

  // Solves every cell not in the checkpoint on `runner`, streaming rows to the files.
  MapResult solve(CaseRunner& runner);

  // Fractions and agreement; with files (writer), commits map.csv and writes map.json.
  MapStats finish_outputs(const MapResult& result, const MapRunInfo& info);

  // The map is complete: delete the checkpoint (after the caller's own outputs are written).
  void remove_checkpoint();

 private:
  std::string out_path(const char* name) const;
  MapSinks sinks();

  MapSpec spec_;
  MapJobOptions options_;
  MapGrid grid_;
  RowStore resumed_;
  std::unique_ptr<CheckpointWriter> checkpoint_;
  std::unique_ptr<MapCsvWriter> csv_;
};

}  // namespace drft
