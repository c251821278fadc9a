#include "drft/solver/map_job.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "drft/campaign/map_debug.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/map_cells.hpp"
#include "drft/solver/map_evaluator.hpp"
#include "drft/solver/map_output.hpp"

namespace drft {

namespace {

// Temporary files a killed run left behind (only the map's own names).
void remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("map", 0) == 0 && name.find(".tmp-") != std::string::npos) std::filesystem::remove(e.path(), ec);
  }
}

// map.csv of a generic map: the base columns from each cell's own setup (its gravity, Fr, angle,
// speed), then a column per axis key.
std::unique_ptr<MapCsvWriter> generic_csv(const std::string& path, const MapSpec& spec, const MapGrid& grid) {
  const std::string extra = "," + spec.generic[0].key + "," + spec.generic[1].key;
  return std::make_unique<MapCsvWriter>(path, spec.base.projectile.radius_m, extra,
                                        [&grid](std::ostream& out, const MapCase& c) {
                                          char buf[64];
                                          std::snprintf(buf, sizeof buf, ",%.10g,%.10g", grid.froude()[c.froude_index],
                                                        grid.angle_deg()[c.angle_index]);
                                          out << buf;
                                        });
}

void write_generic_row(MapCsvWriter& csv, const MapSpec& spec, const MapCase& c, const MapRow& r) {
  MapCase cell = c;
  double radius = std::nan("");
  try {
    const ImpactSpec s = generic_cell_spec(spec, c.gravity_index, c.froude, c.angle_deg);
    cell.gravity_mps2 = s.gravity_mps2;
    cell.froude = s.launch.froude;
    cell.angle_deg = rad_to_deg(s.launch.angle_rad);
    radius = s.projectile.radius_m;
  } catch (const ConfigError&) {  // the row is failed with the reason; its launch is unknown
    cell.froude = cell.angle_deg = std::nan("");
  }
  csv.row(cell, r, radius);
}

}  // namespace

MapJob::MapJob(const MapSpec& spec, MapJobOptions options)
    : spec_(spec), options_(std::move(options)), grid_(map_grid(spec_)) {
  if (options_.out_dir.empty()) return;
  const std::string fingerprint = map_fingerprint(map_spec_to_json(spec_, false).dump());
  if (options_.writer) {
    ensure_directory(options_.out_dir);
    remove_stale_temporaries(options_.out_dir);
  }
  const std::string checkpoint_path = out_path("map.checkpoint");
  if (options_.resume) resumed_ = read_checkpoint(checkpoint_path, fingerprint, grid_.size());
  if (!options_.writer) return;
  checkpoint_ = std::make_unique<CheckpointWriter>(checkpoint_path, fingerprint, options_.resume ? &resumed_ : nullptr);
  csv_ = spec_.is_generic() ? generic_csv(out_path("map.csv"), spec_, grid_)
                            : std::make_unique<MapCsvWriter>(out_path("map.csv"), spec_.base.projectile.radius_m);
}

MapJob::~MapJob() = default;

std::string MapJob::out_path(const char* name) const {
  return (std::filesystem::path(options_.out_dir) / name).string();
}

EvaluatorFactory MapJob::evaluator_factory(PathStore* paths, const PathPlan& plan) const {
  return with_debug_hooks(spec_.is_generic() ? generic_evaluator_factory(spec_)
                                             : impact_evaluator_factory(spec_, paths, plan),
                          spec_.debug);
}

MapSinks MapJob::sinks() {
  MapSinks s;
  if (csv_ || options_.row_seen) {
    s.csv_row = [this](const MapCase& c, const MapRow& r) {
      if (options_.row_seen) options_.row_seen(c, r);
      if (!csv_) return;
      if (spec_.is_generic()) write_generic_row(*csv_, spec_, c, r); else csv_->row(c, r);
    };
  }
  s.finished = [this](const MapCase& c, const MapRow& r) {
    if (checkpoint_) checkpoint_->append(c.cell, r);
    if (options_.case_finished) options_.case_finished();
  };
  s.batch_started = options_.batch_started;
  return s;
}

MapResult MapJob::solve(CaseRunner& runner) {
  MapBuildOptions build;
  build.refine = spec_.refine;
  build.resumed = options_.resume ? &resumed_ : nullptr;
  return build_map(grid_, build, runner, sinks());
}

MapStats MapJob::finish_outputs(const MapResult& result, const MapRunInfo& info) {
  const MapStats stats = compute_map_stats(grid_, result.codes);
  if (!csv_) return stats;
  csv_->commit();
  write_file_atomic(out_path("map.json"), map_summary_json(spec_, grid_, result, stats, info).dump(2) + "\n");
  return stats;
}

void MapJob::remove_checkpoint() {
  if (checkpoint_) checkpoint_->remove();
}

}  // namespace drft
