// drft dem map CONFIG.json [-o DIR] [--threads N] [--resume] [--force] [--no-pictures] [--set KEY=VALUE]...
// The paper's DEM study on the campaign engine: DIR/beds/, DIR/cases/<gravity>/<case>/, map.csv,
// map.json, map.png, map.svg, collapse.png (docs/dem_maps.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "cli_interrupt.hpp"
#include "commands.hpp"
#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_checkpoint.hpp"
#include "drft/campaign/map_csv.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/progress.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/dem_map.hpp"
#include "drft/dem/lammps_map.hpp"
#include "drft/dem/work_bounds.hpp"
#include "map_mpi.hpp"
#include "map_page.hpp"
#include "map_render.hpp"
#include "trajectory_plot.hpp"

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

std::string out_path(const DemMapOptions& o, const std::string& name) {
  return (std::filesystem::path(o.job.out_dir) / name).string();
}

std::string title_of(const DemMapSpec& spec, std::size_t g) {
  std::string label = spec.gravity_labels[g];
  if (!label.empty()) label[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(label[0])));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s%sg = %.4g m/s^2", label.c_str(), label.empty() ? "" : "   ", spec.gravities_mps2[g]);
  return buf;
}

// Rows of earlier runs: the checkpoint and, after an MPI run, the ranks' own checkpoints.
RowStore read_all_checkpoints(const DemMapOptions& o, const std::string& fingerprint, CellIndex size) {
  RowStore rows = read_checkpoint(out_path(o, "map.checkpoint"), fingerprint, size);
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(o.job.out_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("map.checkpoint.rank", 0) != 0) continue;
    for (auto& kv : read_checkpoint(e.path().string(), fingerprint, size)) rows.emplace(kv.first, std::move(kv.second));
  }
  return rows;
}

void remove_rank_checkpoints(const DemMapOptions& o) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(o.job.out_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("map.checkpoint.rank", 0) == 0 || (name.rfind("map.", 0) == 0 && name.find(".tmp-") != std::string::npos)) {
      std::filesystem::remove(e.path(), ec);
    }
  }
}

// The grid case nearest to (Fr, angle) at gravity g, position 0.
MapCase nearest_case(const MapGrid& grid, std::size_t g, double froude, double angle) {
  std::size_t fi = 0, ai = 0;
  for (std::size_t k = 0; k < grid.n_froude(); ++k) {
    if (std::fabs(grid.froude()[k] - froude) < std::fabs(grid.froude()[fi] - froude)) fi = k;
  }
  for (std::size_t k = 0; k < grid.n_angle(); ++k) {
    if (std::fabs(grid.angle_deg()[k] - angle) < std::fabs(grid.angle_deg()[ai] - angle)) ai = k;
  }
  return grid.at(grid.index(g, ai, fi, 0));
}

void write_collapse_png(const DemMapOptions& o, const DemMapSpec& spec, const MapGrid& grid,
                        const std::vector<MapRow>& rows) {
  std::vector<TrajectoryPanel> panels;
  for (const auto& [fr, angle] : spec.collapse_cases) {
    TrajectoryPanel panel;
    for (std::size_t g = 0; g < grid.n_gravity(); ++g) {
      const MapCase c = nearest_case(grid, g, fr, angle);
      if (g == 0) {
        char t[96];
        std::snprintf(t, sizeof t, "Fr %.3g, %.3g deg (position 0)", c.froude, c.angle_deg);
        panel.title = t;
      }
      TrajectorySeries s;
      s.label = title_of(spec, g) + ": " + to_string(rows[c.cell].outcome);
      s.path = read_scaled_path(out_path(o, "cases/" + case_directory_name(spec, c) + "/trajectory.csv"));
      panel.series.push_back(std::move(s));
    }
    panels.push_back(std::move(panel));
  }
  write_trajectory_png(out_path(o, "collapse.png"),
                       "DEM trajectories at every gravity in Froude-scaled space (x/R, z/R): the paper's collapse",
                       panels, 3);
}

void write_pictures(const DemMapOptions& o, const DemMapSpec& spec, const MapGrid& cases, const std::vector<MapRow>& rows,
                    const nlohmann::json& summary) {
  const MapGrid cells = dem_cell_grid(spec);
  std::vector<CellCode> case_codes(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) case_codes[k] = cell_code(rows[k]);
  const std::vector<CellCode> codes = combine_case_codes(cases, case_codes);
  char head[200];
  std::snprintf(head, sizeof head, "DEM behaviour map: %zu angles x %zu Fr, %d positions per cell%s", cells.n_angle(),
                cells.n_froude(), spec.positions, cells.n_gravity() > 1 ? ", cross-gravity agreement " : "");
  std::string heading = head;
  if (cells.n_gravity() > 1) {
    std::snprintf(head, sizeof head, "%.1f %%", 100.0 * summary["cross_gravity_agreement"]["all"].get<double>());
    heading += head;
  }
  MapPicture pic{&cells, &codes, {}, heading};
  for (std::size_t g = 0; g < cells.n_gravity(); ++g) pic.panel_titles.push_back(title_of(spec, g));
  write_map_png(out_path(o, "map.png"), pic);
  write_map_svg(out_path(o, "map.svg"), pic);
  if (spec.case_trajectories && !spec.collapse_cases.empty()) write_collapse_png(o, spec, cases, rows);
}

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
                title_of(spec, g).c_str(), 100 * f["ricochet"].get<double>(), 100 * f["roll_out"].get<double>(),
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

// The work of the gravity's most expensive case (the largest Fr: the smallest time step) over
// outcome.t_max_scaled, bounded like `dem impact` (docs/errors.md, "Bounds on derived work").
DemWork case_work(const DemMapSpec& spec, const Bed& bed) {
  ImpactSpec s = spec.impact;
  s.launch.froude = dem_case_grid(spec).froude().back();
  const double R = s.projectile.radius_m;
  DemWork w;
  w.dt_s = impact_time_step(bed, make_contact_law(spec.contact), s).dt_s;
  w.duration_s = s.outcome.t_max_scaled * time_scale(bed.gravity_mps2, R);
  char buf[96];
  std::snprintf(buf, sizeof buf, "outcome.t_max_scaled %.3g (%.3g s)", s.outcome.t_max_scaled, w.duration_s);
  w.duration = buf;
  w.sample_every_steps = spec.case_trajectories ? s.sample_every_steps : 0;
  return w;
}

// Everything rank 0 writes while the map runs, and the rows of every case for map.json.
struct Writers {
  std::unique_ptr<CheckpointWriter> checkpoint;
  std::unique_ptr<MapCsvWriter> csv;
  std::unique_ptr<Progress> progress;
  std::vector<MapRow> rows;
};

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

int run_dem_map_config(const DemMapOptions& o, const MpiSession& mpi, const nlohmann::json& root,
                       const std::string& config_dir) {
  const bool writer = mpi.rank() == 0;
  const DemMapSpec spec = read_dem_map_config(root, config_dir, o.force);
  if (o.mode == DemMapMode::ExportLammps && spec.impact.freeze.enabled) {
    throw ConfigError("freeze.enabled", "freeze.enabled: frozen grains have no LAMMPS equivalent (LAMMPS integrates "
                                        "every grain); export with --set freeze.enabled=false");
  }
  if (o.mode == DemMapMode::ExportLammps) (void)parse_lammps_release(o.lammps_release);
  const MapGrid cases = dem_case_grid(spec);
  dry_run_point(o.job.dry_run, [&] { return std::to_string(cases.size()) + " DEM impact cases"; });
  const std::size_t threads = o.threads > 0 ? o.threads : default_thread_count();
  if (writer) {
    ensure_directory(o.job.out_dir);
    remove_rank_checkpoints(o);  // stale temporaries; the ranks' checkpoints were read below when resuming
  }
  nlohmann::json fp_config = spec.resolved;
  fp_config["map"].erase("debug");
  if (o.mode == DemMapMode::ClassifyLammps) fp_config["engine"] = "lammps";  // never mixed with drft's rows
  const std::string fingerprint = map_fingerprint(fp_config.dump());
  RowStore resumed;
  if (o.resume) resumed = read_all_checkpoints(o, fingerprint, cases.size());

  // Beds: rank 0 builds or loads them (cached in DIR/beds), the other ranks then load the cache.
  std::vector<std::string> warnings;
  const bool show = writer && progress_enabled(o.job);
  std::unique_ptr<Progress> bed_bar;
  const PhaseProgressFn bed_progress = [&](const char* phase, double done, double total) {
    throw_if_interrupted("DEM map stopped while preparing the beds");
    if (!bed_bar || bed_bar->label() != phase) {
      bed_bar = std::make_unique<Progress>(phase, ProgressQuantity{"sim time", "s", true}, show);
    }
    bed_bar->update_quantity(done, total);
  };
  GravityBeds beds;
  const std::string beds_dir = o.mode == DemMapMode::ClassifyLammps ? o.deck_root + "/beds" : out_path(o, "beds");
  if (writer) beds = prepare_gravity_beds(spec, beds_dir, warnings, bed_progress);
  mpi.barrier();
  if (!writer) beds = prepare_gravity_beds(spec, beds_dir, warnings);
  if (bed_bar) bed_bar->finish();
  for (std::size_t g = 0; g < cases.n_gravity(); ++g) {
    for (std::size_t r = 0; r < cases.repeats(); ++r) {  // every launch point inside its bed (exit 2 otherwise)
      ImpactSpec s = spec.impact;
      s.launch.froude = cases.froude().back();
      s.launch.x_m = repeat_launch_x_m(spec, *beds.beds[g], r);
      check_impact_preconditions(*beds.beds[g], make_contact_law(spec.contact), s);
    }
    check_dem_work(case_work(spec, *beds.beds[g]), DemLimits{});  // the largest Fr takes the most steps
  }
  if (writer && !o.job.quiet) {
    for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  if (o.mode == DemMapMode::ExportLammps) return writer ? export_lammps_map(o, spec, root, config_dir, beds) : kExitOk;

  Writers out;
  out.rows.resize(static_cast<std::size_t>(cases.size()));
  MapSinks sinks;
  if (writer) {
    out.checkpoint = std::make_unique<CheckpointWriter>(out_path(o, "map.checkpoint"), fingerprint, o.resume ? &resumed : nullptr);
    out.csv = std::make_unique<MapCsvWriter>(
        out_path(o, "map.csv"), spec.impact.projectile.radius_m, ",position,launch_x_m",
        [&spec, &beds](std::ostream& os, const MapCase& c) {
          char buf[64];
          std::snprintf(buf, sizeof buf, ",%zu,%.9g", c.repeat, repeat_launch_x_m(spec, *beds.beds[c.gravity_index], c.repeat));
          os << buf;
        });
    sinks.finished = [&](const MapCase& c, const MapRow& r) {
      out.checkpoint->append(c.cell, r);
      if (out.progress) out.progress->advance();
    };
    sinks.batch_started = [&](const std::string&, std::size_t n) {
      out.progress = std::make_unique<Progress>("dem map cases", n, progress_enabled(o.job));
    };
  }
  sinks.csv_row = [&](const MapCase& c, const MapRow& r) {
    out.rows[c.cell] = r;
    if (out.csv) out.csv->row(c, r);
  };
  std::unique_ptr<CheckpointWriter> rank_checkpoint;
  RowCallback local_finished;
  if (mpi.active()) {
    rank_checkpoint = std::make_unique<CheckpointWriter>(out_path(o, "map.checkpoint.rank" + std::to_string(mpi.rank())),
                                                         fingerprint, nullptr);
    local_finished = [&](const MapCase& c, const MapRow& r) { rank_checkpoint->append(c.cell, r); };
  }
  const std::string cases_dir = out_path(o, "cases");
  const EvaluatorFactory factory = with_debug_hooks(
      o.mode == DemMapMode::ClassifyLammps ? lammps_map_evaluator_factory(spec, o.deck_root, cases_dir)
                                           : dem_map_evaluator_factory(spec, beds, cases_dir, &cli_cancel_token()),
      spec.debug);
  std::unique_ptr<CaseRunner> runner =
      make_distributed_runner(std::make_unique<ThreadRunner>(factory, threads, &cli_cancel_token()), mpi, local_finished);
  MapBuildOptions build;
  build.resumed = o.resume ? &resumed : nullptr;
  const MapResult result = build_map(cases, build, *runner, sinks);
  if (out.progress) out.progress->finish();
  if (rank_checkpoint) rank_checkpoint->remove();
  mpi.barrier();
  if (!writer) return kExitOk;

  out.csv->commit();
  const nlohmann::json collapse = trajectory_collapse_json(spec, cases, cases_dir);
  nlohmann::json summary = dem_map_json(spec, cases, out.rows, result, beds, collapse,
                                        MapRunInfo{threads, static_cast<std::size_t>(mpi.size()), o.resume}, cases_dir);
  summary["warnings"] = warnings;
  write_file_atomic(out_path(o, "map.json"), summary.dump(2) + "\n");
  if (o.pictures) write_pictures(o, spec, cases, out.rows, summary);
  // map.checkpoint stays: it is the record of every case, and `--resume` on a finished directory
  // rebuilds all outputs from it without running a case (cases take minutes each).
  if (o.html) write_map_page({o.job.out_dir}, out_path(o, "map.html"));
  remove_rank_checkpoints(o);
  if (!o.job.quiet) print_summary(o, spec, result, summary);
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
