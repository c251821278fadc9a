// Building a behaviour map: full grid or adaptive refinement over a CaseRunner.
//
// Full grid: cases go to the runner in chunks of grid order and each chunk's rows are
// streamed to the csv sink at once, so only the per-cell outcome codes stay in memory.
// Adaptive: a coarse lattice is solved first; every cell whose four corners disagree (or
// include an unresolved / failed case) is split in two along each axis with more than one
// step left, until the cells are one grid step wide; cells inside uniform regions take
// their corners' outcome (status "inferred").
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "drft/campaign/map_grid.hpp"
#include "drft/campaign/map_row.hpp"
#include "drft/campaign/map_runner.hpp"

namespace drft {

enum class RefineMode { Full, Adaptive };
std::string to_string(RefineMode m);  // "full", "adaptive"

struct RefineOptions {
  RefineMode mode = RefineMode::Full;
  long coarse_step = 8;  // adaptive: spacing of the first lattice in grid cells (power of 2)
};

using RowStore = std::unordered_map<CellIndex, MapRow>;

struct MapSinks {
  RowCallback csv_row;   // every cell exactly once, in grid order (may be empty)
  RowCallback finished;  // each case solved in this run, as it finishes (checkpoint, progress)
  // A batch of `count` cases is about to be solved (progress); label "map" or "level N".
  std::function<void(const std::string& label, std::size_t count)> batch_started;
};

struct MapBuildOptions {
  RefineOptions refine;
  std::size_t chunk = 4096;           // full grid: cases per runner batch
  const RowStore* resumed = nullptr;  // rows already finished (checkpoint); not solved again
};

struct MapResult {
  std::vector<CellCode> codes;        // outcome of every cell, grid order
  std::uint64_t solved_this_run = 0;  // impacts solved by the runner
  std::uint64_t from_checkpoint = 0;  // rows taken from `resumed`
  std::uint64_t inferred = 0;         // adaptive cells filled from corners
  std::uint64_t failed = 0;
  std::uint64_t unresolved = 0;
  double solve_seconds = 0;           // sum of per-case solve times (this run)
  double wall_seconds = 0;
  std::size_t levels = 0;             // adaptive refinement levels (1 for the full grid)
  std::uint64_t impacts() const { return solved_this_run + from_checkpoint; }
};

// How the job ran (for map.json timings).
struct MapRunInfo {
  std::size_t threads = 1;
  std::size_t ranks = 1;
  bool resumed = false;
};

MapResult build_map(const MapGrid& grid, const MapBuildOptions& options, CaseRunner& runner, const MapSinks& sinks);

}  // namespace drft
