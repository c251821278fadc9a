// drft dem map CONFIG.json [-o DIR] [--threads N] [--resume] [--force] [--no-pictures] [--set KEY=VALUE]...
// The paper's DEM study on the campaign engine: DIR/beds/, DIR/cases/<gravity>/<case>/, map.csv,
// map.json, map.png, map.svg, collapse.png (docs/dem_maps.md).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "cli_interrupt.hpp"
#include "commands.hpp"
#include "drft/common/error.hpp"
#include "drft/common/progress.hpp"
#include "drft/dem/dem_map_job.hpp"
#include "drft/dem/lammps_map.hpp"
#include "dem_map_pictures.hpp"
#include "map_mpi.hpp"
#include "map_page.hpp"

namespace drft::cli {

namespace {

using namespace drft::dem;

// What `dem map` does with the cases: run them, write them as LAMMPS decks, or judge LAMMPS runs.
enum class DemMapMode { Simulate, ExportLammps, ClassifyLammps };

struct DemMapOptions {
  JobOptions job;
  std::size_t threads = 0;
  bool resume = false;
  bool force = false;
  bool pictures = true;
  bool html = true;
  DemMapMode mode = DemMapMode::Simulate;
  std::string lammps_release = "2021";  // export: conventions of the LAMMPS that runs the decks
  double lammps_duration_s = 0.0;       // export: simulated time per case [s]; <= 0: t_max_scaled sqrt(R/g)
  std::string deck_root;                // classify: the export directory (its beds/ and cases/)
};

void print_summary(const DemMapOptions& o, const DemMapSpec& spec, const MapResult& r, const nlohmann::json& j) {
  std::printf("dem map: %llu cases (%zu gravities x %lld angles x %lld Fr x %d positions): %llu solved, %llu from the "
              "checkpoint, in %.1f s\n",
              static_cast<unsigned long long>(r.impacts()), spec.gravities_mps2.size(),
              static_cast<long long>(spec.angle_deg.count), static_cast<long long>(spec.froude.count), spec.positions,
              static_cast<unsigned long long>(r.solved_this_run), static_cast<unsigned long long>(r.from_checkpoint),
              r.wall_seconds);
  for (std::size_t g = 0; g < spec.gravities_mps2.size(); ++g) {
    const auto& f = j["gravities"][g]["area_fractions"];
    std::printf("  %-28s ricochet %5.1f %%  roll_out %5.1f %%  full_stop %5.1f %%  mixed %5.1f %%  unresolved %5.1f %%\n",
                dem_map_gravity_title(spec, g).c_str(), 100 * f["ricochet"].get<double>(), 100 * f["roll_out"].get<double>(),
                100 * f["full_stop"].get<double>(), 100 * f["mixed"].get<double>(),
                100 * (f["unresolved"].get<double>() + f["failed"].get<double>()));
  }
  if (spec.gravities_mps2.size() > 1) {
    std::printf("  cross-gravity agreement: %.1f %% of cells\n",
                100.0 * j["cross_gravity_agreement"]["all"].get<double>());
  }
  if (r.failed + r.unresolved > 0) {
    std::printf("  %llu failed and %llu unresolved cases (status column of map.csv)\n",
                static_cast<unsigned long long>(r.failed), static_cast<unsigned long long>(r.unresolved));
  }
  std::printf("  wrote %s/map.csv, map.json%s, cases/\n", o.job.out_dir.c_str(),
              o.pictures ? ", map.png, map.svg, collapse.png" : "");
}

int export_lammps_map(const DemMapOptions& o, const DemMapSpec& spec, const nlohmann::json& root,
                      const std::string& config_dir, const GravityBeds& beds) {
  LammpsExportOptions lo;
  lo.release = parse_lammps_release(o.lammps_release);
  lo.duration_s = o.lammps_duration_s;
  const nlohmann::json m = export_map_decks(spec, root, config_dir, beds, lo, o.job.out_dir);
  if (!o.job.quiet) {
    std::printf("dem map --export-lammps: %llu decks (LAMMPS %s conventions), data files shared per gravity: %zu\n",
                m.at("decks").get<unsigned long long>(), o.lammps_release.c_str(), m.at("data_files").size());
    std::printf("  pair_coeff * * %s\n", m.at("pair_coeff").get<std::string>().c_str());
    for (const auto& n : m.at("not_mapped")) std::printf("  not mapped: %s\n", n.get<std::string>().c_str());
    std::printf("  run: NP=2 %s/run_all.sh, then drft dem classify-lammps %s\n", o.job.out_dir.c_str(),
                o.job.out_dir.c_str());
  }
  return kExitOk;
}

DemMapJobOptions job_options(const DemMapOptions& o, const MpiSession& mpi) {
  DemMapJobOptions j;
  j.out_dir = o.job.out_dir;
  j.resume = o.resume;
  j.writer = mpi.rank() == 0;
  j.rank = mpi.active() ? mpi.rank() : -1;
  j.engine = o.mode == DemMapMode::ClassifyLammps ? DemMapEngine::ClassifyLammps : DemMapEngine::Simulate;
  j.deck_root = o.deck_root;
  j.cancel = &cli_cancel_token();
  return j;
}

int run_dem_map_config(const DemMapOptions& o, const MpiSession& mpi, const nlohmann::json& root,
                       const std::string& config_dir) {
  const bool writer = mpi.rank() == 0;
  DemMapSpec spec = read_dem_map_config(root, config_dir, o.force);
  if (o.mode == DemMapMode::ExportLammps && spec.impact.freeze.enabled) {
    throw ConfigError("freeze.enabled", "freeze.enabled: frozen grains have no LAMMPS equivalent (LAMMPS integrates "
                                        "every grain); export with --set freeze.enabled=false");
  }
  if (o.mode == DemMapMode::ExportLammps) (void)parse_lammps_release(o.lammps_release);
  dry_run_point(o.job.dry_run, [&] { return std::to_string(dem_case_grid(spec).size()) + " DEM impact cases"; });
  const std::size_t threads = o.threads > 0 ? o.threads : default_thread_count();

  // Beds: rank 0 builds or loads them (cached in DIR/beds), the other ranks then load the cache.
  DemMapJobOptions options = job_options(o, mpi);
  std::unique_ptr<Progress> bed_bar, bar;
  const bool show = writer && progress_enabled(o.job);
  options.bed_progress = [&](const char* phase, double done, double total) {
    if (!bed_bar || bed_bar->label() != phase) {
      bed_bar = std::make_unique<Progress>(phase, ProgressQuantity{"sim time", "s", true}, show);
    }
    bed_bar->update_quantity(done, total);
  };
  options.batch_started = [&](const std::string&, std::size_t n) {
    bar = std::make_unique<Progress>("dem map cases", n, progress_enabled(o.job));
  };
  options.case_finished = [&] {
    if (bar) bar->advance();
  };
  DemMapJob job(std::move(spec), std::move(options));
  if (writer) job.prepare_beds();
  mpi.barrier();
  if (!writer) job.prepare_beds();
  if (bed_bar) bed_bar->finish();
  if (writer && !o.job.quiet) {
    for (const auto& w : job.warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  if (o.mode == DemMapMode::ExportLammps) {
    return writer ? export_lammps_map(o, job.spec(), root, config_dir, job.beds()) : kExitOk;
  }

  const RowCallback local_finished = job.rank_row_callback();
  std::unique_ptr<CaseRunner> runner = make_distributed_runner(
      std::make_unique<ThreadRunner>(job.evaluator_factory(), threads, &cli_cancel_token()), mpi, local_finished);
  const MapResult result = job.solve(*runner);
  if (bar) bar->finish();
  const nlohmann::json summary =
      job.finish_outputs(result, MapRunInfo{threads, static_cast<std::size_t>(mpi.size()), o.resume});
  mpi.barrier();
  if (!writer) return kExitOk;
  if (o.pictures) write_dem_map_pictures(o.job.out_dir, job.spec(), job.cases(), job.rows(), summary);
  if (o.html) write_map_page({o.job.out_dir}, job.out_path("map.html"));
  job.remove_rank_checkpoints();
  if (!o.job.quiet) print_summary(o, job.spec(), result, summary);
  return kExitOk;
}

int run_dem_map(const DemMapOptions& o, const MpiSession& mpi) {
  const nlohmann::json root = load_config(o.job);
  return run_dem_map_config(o, mpi, root, std::filesystem::path(o.job.config).parent_path().string());
}

}  // namespace

int classify_lammps_map(const std::string& dir, const std::string& out_dir, bool quiet) {
  const nlohmann::json m = read_lammps_map_export(dir);
  DemMapOptions o;
  o.job.out_dir = out_dir.empty() ? dir : out_dir;
  o.job.quiet = quiet;
  o.force = true;
  o.mode = DemMapMode::ClassifyLammps;
  o.deck_root = dir;
  const MpiSession mpi;
  return run_dem_map_config(o, mpi, m.at("config"), m.at("config_dir").get<std::string>());
}

void add_dem_map_command(CLI::App& dem, int& exit_code) {
  auto opts = std::make_shared<DemMapOptions>();
  CLI::App* cmd = dem.add_subcommand(
      "map", "DEM behaviour map over Fr x angle x gravities, two impactor positions per cell: map.csv, map.json, "
             "map.png, collapse.png, cases/");
  cmd->footer(
      "Examples:\n  drft dem map data/configs/dem_map_paper.json -o out/dem_map --progress\n"
      "  drft dem map data/configs/dem_map_paper.json -o out/dem_map --resume\n"
      "  mpirun -np 8 drft dem map data/configs/dem_map_bennu.json -o out/dem_map_bennu\n"
      "Exit status: 0 map written (failed cases are reported in map.csv / map.json), 2 bad usage or config, "
      "3 runtime failure, 130 interrupted (rerun with --resume).");
  add_job_options(*cmd, opts->job, "out/dem_map", "map.angle_deg.count=3");
  cmd->add_option("--threads", opts->threads, "Worker threads per process (default: hardware concurrency)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--resume", opts->resume, "Continue from DIR/map.checkpoint left by an interrupted run");
  cmd->add_flag("--force", opts->force, "Allow maps of more than 1e7 cells");
  cmd->add_flag("!--no-pictures", opts->pictures, "Skip map.png, map.svg and collapse.png");
  cmd->add_flag("!--no-html", opts->html, "Skip the explorer page map.html");
  auto* lmp = cmd->add_flag_callback(
      "--export-lammps", [opts] { opts->mode = DemMapMode::ExportLammps; },
      "Run no case: write every case as a LAMMPS deck under DIR (beds/, cases/, run_all.sh, lammps_map.json); "
      "after the LAMMPS runs, `drft dem classify-lammps DIR` writes the map (needs freeze.enabled=false)");
  cmd->add_option("--lammps-release", opts->lammps_release,
                  "With --export-lammps: contact-law conventions of the LAMMPS that runs the decks: 2021 or 2026")
      ->capture_default_str()
      ->needs(lmp);
  cmd->add_option("--duration-s", opts->lammps_duration_s,
                  "With --export-lammps: simulated time per case after the nominal launch [s] (default: "
                  "outcome.t_max_scaled sqrt(R/g))")
      ->needs(lmp);
  cmd->callback([opts, &exit_code]() {
    const InterruptScope on_sigint;
    MpiSession mpi;
    exit_code = guarded_job(opts->job.config, "dem map", [&] { return run_dem_map(*opts, mpi); });
    if (exit_code != kExitOk && mpi.active()) mpi.abort(exit_code);
  });
}

}  // namespace drft::cli
