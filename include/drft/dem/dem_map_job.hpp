// One DEM behaviour map as a job, shared by `drft dem map` and the Python module (drft.dem.map):
// the case grid, the checkpoint (resume; under MPI each rank's own checkpoint too), the beds per
// gravity (built or loaded, cached in DIR/beds), the launch checks, map.csv streamed as cases
// finish, the case evaluators (drft's DEM, or judging exported LAMMPS runs), the build over a
// CaseRunner, and map.json with the trajectory collapse. Pictures, the explorer page, MPI
// transport and printing stay in the interfaces (docs/dem_maps.md).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_checkpoint.hpp"
#include "drft/campaign/map_csv.hpp"
#include "drft/campaign/map_runner.hpp"
#include "drft/common/cancel.hpp"
#include "drft/dem/dem_map.hpp"

namespace drft::dem {

// What evaluates the cases: drft's DEM, or the LAMMPS runs of an exported map (classify-lammps).
enum class DemMapEngine { Simulate, ClassifyLammps };

struct DemMapJobOptions {
  std::string out_dir;            // required: beds/, cases/, map.checkpoint, map.csv, map.json
  bool resume = false;            // continue from the checkpoints in out_dir
  bool writer = true;             // this process writes the shared files (false on MPI ranks > 0)
  int rank = -1;                  // >= 0 under MPI: this rank also keeps map.checkpoint.rank<rank>
  DemMapEngine engine = DemMapEngine::Simulate;
  std::string deck_root;          // ClassifyLammps: the export directory (its beds/ and cases/)
  const CancelToken* cancel = nullptr;  // stops a running case within 1000 steps (must outlive the job)
  PhaseProgressFn bed_progress;   // building or relaxing a bed (phase, simulated time done, total)
  // Progress: a batch of `count` cases starts, and each case finishes (writer only).
  std::function<void(const std::string& label, std::size_t count)> batch_started;
  std::function<void()> case_finished;
  RowCallback row_seen;           // every case once, in grid order, as map.csv gets it (may be empty)
};

class DemMapJob {
 public:
  // Makes the case grid and the fingerprint; the writer creates out_dir and drops stale
  // temporaries; when resuming, reads the checkpoint and the ranks' checkpoints.
  DemMapJob(DemMapSpec spec, DemMapJobOptions options);
  ~DemMapJob();
  DemMapJob(const DemMapJob&) = delete;
  DemMapJob& operator=(const DemMapJob&) = delete;

  const DemMapSpec& spec() const { return spec_; }
  const MapGrid& cases() const { return cases_; }
  const GravityBeds& beds() const { return beds_; }
  // Notes for the user from preparing the beds (another contact law, a relax that did not converge).
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Builds or loads the bed of every gravity and checks every launch point and the work of the costliest
  // case (ConfigError, exit 2, before any case runs). Under MPI the writer calls it first and the
  // other ranks after a barrier, so that they load the writer's cache.
  void prepare_beds();

  // The evaluators of the options' engine (with the config's debug hooks). Needs prepare_beds().
  EvaluatorFactory evaluator_factory() const;
  // For a distributed runner: records a case finished on this rank in its own checkpoint (empty
  // without a rank).
  RowCallback rank_row_callback();

  // Solves every case not in the checkpoints on `runner`, streaming rows to the files.
  MapResult solve(CaseRunner& runner);

  // The rows of every case, grid order (after solve).
  const std::vector<MapRow>& rows() const { return rows_; }

  // The writer commits map.csv and writes map.json (returned, also to the other ranks: an empty
  // object there); every rank drops its own checkpoint. map.checkpoint stays: it is the record of
  // every case, and a resume on a finished directory rebuilds the outputs without running a case.
  nlohmann::json finish_outputs(const MapResult& result, const MapRunInfo& info);

  // After the interfaces' own outputs: the ranks' checkpoints and stale temporaries go (writer).
  void remove_rank_checkpoints() const;

  std::string out_path(const std::string& name) const;
  std::string cases_dir() const { return out_path("cases"); }

 private:
  MapSinks sinks();
  std::string beds_dir() const;

  DemMapSpec spec_;
  DemMapJobOptions options_;
  MapGrid cases_;
  std::string fingerprint_;
  RowStore resumed_;
  GravityBeds beds_;
  std::vector<std::string> warnings_;
  std::vector<MapRow> rows_;
  std::unique_ptr<CheckpointWriter> checkpoint_, rank_checkpoint_;
  std::unique_ptr<MapCsvWriter> csv_;
};

}  // namespace drft::dem
