// A whole calibration as a job, shared by `drft calibrate` and the Python module: the beds (main,
// wider, other gravity; cached in the work directory), every plate run (threads, per-run results
// files for resume), the analysis, and the files (the medium, WORK/medium.json, the tabulated
// medium, alpha_table.csv, calibration.json). The pictures are an output layer of the interfaces
// (tools/calibrate_plots.hpp), drawn from the returned Calibration.
#pragma once

#include <functional>
#include <string>

#include "drft/calibration/analysis.hpp"
#include "drft/calibration/plate_runs.hpp"
#include "drft/calibration/spec.hpp"
#include "drft/common/cancel.hpp"

namespace drft::calibration {

struct JobOptions {
  std::string work_dir;     // beds, runs/, calibration.json, alpha_table.csv (created if absent)
  std::string medium_path;  // the medium file to write; empty: WORK/medium.json
  int threads = 0;          // plate runs in parallel; 0: hardware concurrency
  bool resume = false;      // reuse beds and runs in WORK made with the same settings
  const CancelToken* cancel = nullptr;         // stops bed building and runs (finished runs stay)
  std::function<void(const std::string&)> note;  // one line of news (a bed built or reused, the plan)
  std::function<void(std::size_t runs)> runs_started;  // the beds are ready, `runs` plate runs start
  RunDone run_done;         // after each plate run (serialised): result, finished weight, total weight
};

struct JobResult {
  std::vector<RunResult> results;  // every plate run; calibration.runs point into it (moving keeps them valid)
  Calibration calibration;
  BedStats main_bed;
  std::size_t runs = 0;
  int threads = 1;
  double wall_seconds = 0.0;
  std::string medium_path;  // where the medium was written
};

// The work directory a config names by default: out/calibrate_<name>.
std::string default_work_dir(const CalibrationSpec& spec);

JobResult run_calibration_job(const CalibrationSpec& spec, const JobOptions& options);

}  // namespace drft::calibration
