// The single DEM jobs (`drft dem bed|impact|intrude`, drft.dem.bed|impact|intrude) as library
// calls: a job's work bounded, its bed loaded (and re-gravitated), the run, and its files
// (summary.json and the bed file, trajectory.csv or force_log.csv, frames). The interfaces only
// read the config, show progress and print. Each job is split where `--dry-run` stops: `prepare_*`
// reads and checks everything (files included) and writes nothing; `run_*` runs and writes.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/common/cancel.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_job.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/dem/impact.hpp"
#include "drft/dem/intrusion.hpp"

namespace drft::dem {

struct DemJobOptions {
  std::string out_dir;                 // the job's files go here (created)
  const CancelToken* cancel = nullptr;  // stops the run within 1000 DEM steps (InterruptedError), no summary
  // (phase, done, total) every 1000 steps: "settle", "relax", "impact" [sim time, s], "intrude" [travel, m].
  PhaseProgressFn progress;
  std::function<void(const std::string&)> warn;  // a warning for the user (soft bed, no convergence)
};

// --- dem bed ---------------------------------------------------------------------------------
// Work bounds (a deposit is bounded by its settle time over its step); throws ConfigError.
void prepare_bed_job(const BedJob& job, const ContactLaw& law);
struct BedJobRun {
  Bed bed;
  std::string bed_path;  // out_dir/job.bed_file
  double packing_fraction = 0.0;
  nlohmann::json summary;  // summary.json's content
};
BedJobRun run_bed_job_to_files(const BedJob& job, const ContactLaw& law, const DemJobOptions& o);

// --- dem impact ------------------------------------------------------------------------------
// Loads the bed and checks the impact's preconditions and work bounds; `summary` gets bed_file.
Bed prepare_impact_job(const ImpactJob& job, const ContactLaw& law, nlohmann::json& summary);
struct ImpactJobRun {
  ImpactResult result;
  int frames = 0;
  nlohmann::json summary;
  bool clock_failure = false;  // the run's clock stopped advancing: a runtime failure (exit 3)
};
ImpactJobRun run_impact_job(const ImpactJob& job, const ContactLaw& law, Bed bed, nlohmann::json summary,
                            const DemJobOptions& o);

// --- dem intrude -----------------------------------------------------------------------------
Bed prepare_intrude_job(const IntrudeJob& job, const ContactLaw& law, nlohmann::json& summary);
struct IntrudeJobRun {
  IntrusionResult result;
  double length_m = 1.0;  // the plate length (1 for a disc): the force per length divides by it
  nlohmann::json summary;
};
IntrudeJobRun run_intrude_job(const IntrudeJob& job, const ContactLaw& law, Bed bed, nlohmann::json summary,
                              const DemJobOptions& o);

}  // namespace drft::dem
