#include "drft/dem/dem_map_job.hpp"

#include <cstdio>
#include <filesystem>

#include "drft/campaign/map_debug.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/lammps_map.hpp"
#include "drft/dem/work_bounds.hpp"

namespace drft::dem {

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool is_temporary(const std::string& name) { return starts_with(name, "map.") && name.find(".tmp-") != std::string::npos; }

// Files of the map's own names matching `drop` in dir.
void remove_map_files(const std::string& dir, bool (*drop)(const std::string&)) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (drop(e.path().filename().string())) std::filesystem::remove(e.path(), ec);
  }
}

// The work of the gravity's most expensive case (the largest Fr: the smallest time step) over
// outcome.t_max_scaled, bounded like `dem impact` (docs/errors.md, "Bounds on derived work").
DemWork case_work(const DemMapSpec& spec, const Bed& bed) {
  ImpactSpec s = spec.impact;
  s.launch.froude = dem_case_grid(spec).froude().back();
  DemWork w;
  w.dt_s = impact_time_step(bed, make_contact_law(spec.contact), s).dt_s;
  w.duration_s = s.outcome.t_max_scaled * time_scale(bed.gravity_mps2, s.projectile.radius_m);
  char buf[96];
  std::snprintf(buf, sizeof buf, "outcome.t_max_scaled %.3g (%.3g s)", s.outcome.t_max_scaled, w.duration_s);
  w.duration = buf;
  w.sample_every_steps = spec.case_trajectories ? s.sample_every_steps : 0;
  return w;
}

std::string job_fingerprint(const DemMapSpec& spec, DemMapEngine engine) {
  nlohmann::json config = spec.resolved;
  config["map"].erase("debug");
  if (engine == DemMapEngine::ClassifyLammps) config["engine"] = "lammps";  // never mixed with drft's rows
  return map_fingerprint(config.dump());
}

}  // namespace

DemMapJob::DemMapJob(DemMapSpec spec, DemMapJobOptions options)
    : spec_(std::move(spec)), options_(std::move(options)), cases_(dem_case_grid(spec_)),
      fingerprint_(job_fingerprint(spec_, options_.engine)) {
  if (options_.out_dir.empty()) throw Error("DemMapJob: a DEM map needs an output directory (beds/, cases/)");
  if (options_.writer) {
    ensure_directory(options_.out_dir);
    remove_map_files(options_.out_dir, &is_temporary);  // a killed run's; its checkpoints are read below
  }
  if (options_.resume) {  // the map's checkpoint and, after an MPI run, the ranks' own
    resumed_ = read_checkpoint(out_path("map.checkpoint"), fingerprint_, cases_.size());
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(options_.out_dir, ec)) {
      if (!starts_with(e.path().filename().string(), "map.checkpoint.rank")) continue;
      for (auto& kv : read_checkpoint(e.path().string(), fingerprint_, cases_.size())) {
        resumed_.emplace(kv.first, std::move(kv.second));
      }
    }
  }
  rows_.resize(static_cast<std::size_t>(cases_.size()));
}

DemMapJob::~DemMapJob() = default;

std::string DemMapJob::out_path(const std::string& name) const {
  return (std::filesystem::path(options_.out_dir) / name).string();
}

std::string DemMapJob::beds_dir() const {
  return options_.engine == DemMapEngine::ClassifyLammps ? options_.deck_root + "/beds" : out_path("beds");
}

void DemMapJob::prepare_beds() {
  const CancelToken* cancel = options_.cancel;
  const PhaseProgressFn shown = options_.writer ? options_.bed_progress : nullptr;
  const PhaseProgressFn progress = [cancel, shown](const char* phase, double done, double total) {
    throw_if_cancelled(cancel, "DEM map: preparing the beds");
    if (shown) shown(phase, done, total);
  };
  beds_ = prepare_gravity_beds(spec_, beds_dir(), warnings_, progress);
  for (std::size_t g = 0; g < cases_.n_gravity(); ++g) {
    for (std::size_t r = 0; r < cases_.repeats(); ++r) {  // every launch point inside its bed
      ImpactSpec s = spec_.impact;
      s.launch.froude = cases_.froude().back();
      s.launch.x_m = repeat_launch_x_m(spec_, *beds_.beds[g], r);
      check_impact_preconditions(*beds_.beds[g], make_contact_law(spec_.contact), s);
    }
    check_dem_work(case_work(spec_, *beds_.beds[g]), DemLimits{});  // the largest Fr takes the most steps
  }
}

EvaluatorFactory DemMapJob::evaluator_factory() const {
  if (beds_.beds.empty()) throw Error("DemMapJob: prepare_beds() before evaluator_factory()");
  return with_debug_hooks(options_.engine == DemMapEngine::ClassifyLammps
                              ? lammps_map_evaluator_factory(spec_, options_.deck_root, cases_dir())
                              : dem_map_evaluator_factory(spec_, beds_, cases_dir(), options_.cancel),
                          spec_.debug);
}

RowCallback DemMapJob::rank_row_callback() {
  if (options_.rank < 0) return {};
  rank_checkpoint_ = std::make_unique<CheckpointWriter>(out_path("map.checkpoint.rank" + std::to_string(options_.rank)),
                                                        fingerprint_, nullptr);
  return [this](const MapCase& c, const MapRow& r) { rank_checkpoint_->append(c.cell, r); };
}

MapSinks DemMapJob::sinks() {
  MapSinks s;
  s.csv_row = [this](const MapCase& c, const MapRow& r) {
    rows_[c.cell] = r;
    if (options_.row_seen) options_.row_seen(c, r);
    if (csv_) csv_->row(c, r);
  };
  if (!options_.writer) return s;
  s.finished = [this](const MapCase& c, const MapRow& r) {
    checkpoint_->append(c.cell, r);
    if (options_.case_finished) options_.case_finished();
  };
  s.batch_started = options_.batch_started;
  return s;
}

MapResult DemMapJob::solve(CaseRunner& runner) {
  if (options_.writer) {
    checkpoint_ = std::make_unique<CheckpointWriter>(out_path("map.checkpoint"), fingerprint_,
                                                     options_.resume ? &resumed_ : nullptr);
    csv_ = std::make_unique<MapCsvWriter>(
        out_path("map.csv"), spec_.impact.projectile.radius_m, ",position,launch_x_m",
        [this](std::ostream& os, const MapCase& c) {
          char buf[64];
          std::snprintf(buf, sizeof buf, ",%zu,%.9g", c.repeat,
                        repeat_launch_x_m(spec_, *beds_.beds[c.gravity_index], c.repeat));
          os << buf;
        });
  }
  MapBuildOptions build;
  build.resumed = options_.resume ? &resumed_ : nullptr;
  return build_map(cases_, build, runner, sinks());
}

nlohmann::json DemMapJob::finish_outputs(const MapResult& result, const MapRunInfo& info) {
  if (rank_checkpoint_) rank_checkpoint_->remove();
  if (!options_.writer) return nlohmann::json::object();
  csv_->commit();
  const nlohmann::json collapse = trajectory_collapse_json(spec_, cases_, cases_dir());
  nlohmann::json summary = dem_map_json(spec_, cases_, rows_, result, beds_, collapse, info, cases_dir());
  summary["warnings"] = warnings_;
  write_file_atomic(out_path("map.json"), summary.dump(2) + "\n");
  return summary;
}

void DemMapJob::remove_rank_checkpoints() const {
  if (!options_.writer) return;
  remove_map_files(options_.out_dir, [](const std::string& name) {
    return starts_with(name, "map.checkpoint.rank") || is_temporary(name);
  });
}

}  // namespace drft::dem
