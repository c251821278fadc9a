// drft map CONFIG.json [-o DIR] [--threads N] [--resume] [--force] [--no-pictures] [--no-html] [--set KEY=VALUE]...
// Behaviour maps: map.csv, map.json, map.png, map.svg, map_trajectories.json, map.html (docs/maps.md).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <memory>

#include "cli_common.hpp"
#include "cli_interrupt.hpp"
#include "commands.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/progress.hpp"
#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_checkpoint.hpp"
#include "drft/campaign/map_paths.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/map_cells.hpp"
#include "drft/solver/map_evaluator.hpp"
#include "drft/solver/map_job.hpp"
#include "drft/solver/map_output.hpp"
#include "drft/solver/map_spec.hpp"
#include "drft/campaign/map_stats.hpp"
#include "map_mpi.hpp"
#include "map_page.hpp"
#include "map_render.hpp"

namespace drft::cli {

namespace {

struct MapCliOptions {
  JobOptions job;
  std::size_t threads = 0;  // 0: hardware concurrency
  bool resume = false;
  bool force = false;
  bool pictures = true;
  bool html = true;  // map_trajectories.json and map.html
};

std::string out_path(const MapCliOptions& o, const char* name) {
  return (std::filesystem::path(o.job.out_dir) / name).string();
}

std::string panel_title(const MapSpec& spec, std::size_t g) {
  std::string label = spec.gravity_labels[g];
  if (!label.empty()) label[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(label[0])));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s%sg = %.4g m/s^2", label.c_str(), label.empty() ? "" : "   ",
                spec.gravities_mps2[g]);
  return buf;
}

// "55 angles x 65 Fr", "55 angles x 65 speeds", "11 launch.froude x 9 medium.lambda" (y x x).
std::string grid_words(const MapSpec& spec, const MapGrid& grid) {
  char buf[256];
  if (spec.is_generic()) {
    std::snprintf(buf, sizeof buf, "%zu %s x %zu %s", grid.n_angle(), spec.generic[1].key.c_str(), grid.n_froude(),
                  spec.generic[0].key.c_str());
  } else {
    std::snprintf(buf, sizeof buf, "%zu angles x %zu %s", grid.n_angle(), grid.n_froude(),
                  spec.speed_reference_gravity_mps2 > 0 ? "speeds" : "Fr");
  }
  return buf;
}

std::string heading(const MapSpec& spec, const MapGrid& grid, const MapStats& stats) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "DRFT behaviour map (medium %s): %s per gravity%s", spec.base.medium.name.c_str(),
                grid_words(spec, grid).c_str(),
                grid.n_gravity() > 1 ? ", cross-gravity agreement " : "");
  std::string h = buf;
  if (grid.n_gravity() > 1) {
    std::snprintf(buf, sizeof buf, "%.2f %%", 100.0 * stats.agreement_all);
    h += buf;
  }
  return h;
}

void print_summary(const MapSpec& spec, const MapGrid& grid, const MapResult& r, const MapStats& stats,
                   const MapCliOptions& o) {
  std::printf("map: %llu cells (%s x %zu gravities), %s: %llu impacts solved (%.1f %% of cells",
              static_cast<unsigned long long>(grid.size()), grid_words(spec, grid).c_str(), grid.n_gravity(),
              to_string(spec.refine.mode).c_str(), static_cast<unsigned long long>(r.impacts()),
              100.0 * static_cast<double>(r.impacts()) / static_cast<double>(grid.size()));
  if (r.from_checkpoint > 0) std::printf(", %llu from the checkpoint", static_cast<unsigned long long>(r.from_checkpoint));
  std::printf(") in %.2f s\n", r.wall_seconds);
  for (std::size_t g = 0; g < stats.gravities.size(); ++g) {
    const GravityStats& s = stats.gravities[g];
    std::printf("  %-28s ricochet %5.1f %%  roll_out %5.1f %%  full_stop %5.1f %%  roll_out/ricochet %.3f\n",
                panel_title(spec, g).c_str(), 100 * s.fractions[0], 100 * s.fractions[1], 100 * s.fractions[2],
                s.roll_out_to_ricochet);
  }
  if (spec.speed_reference_gravity_mps2 > 0) {
    std::printf("  launch speeds %.4g .. %.4g m/s at g = %.4g m/s^2 (Fr %.4g .. %.4g at every gravity; map.csv speed_mps "
                "is each row's own)\n", spec.speed_mps.min, spec.speed_mps.max, spec.speed_reference_gravity_mps2,
                spec.froude.min, spec.froude.max);
  }
  if (grid.n_gravity() > 1) std::printf("  cross-gravity agreement: %.4f %% of cells\n", 100.0 * stats.agreement_all);
  if (r.failed + r.unresolved > 0) {
    std::printf("  %llu failed and %llu unresolved cases (status column of map.csv)\n",
                static_cast<unsigned long long>(r.failed), static_cast<unsigned long long>(r.unresolved));
  }
  std::printf("  wrote %s/map.csv, map.json%s%s\n", o.job.out_dir.c_str(), o.pictures ? ", map.png, map.svg" : "",
              o.html && !spec.is_generic() ? ", map_trajectories.json, map.html" : "");
  if (o.html && spec.is_generic()) {
    std::printf("  no explorer page (map.html) for a map over generic axes: it shows Fr x angle maps only\n");
  }
}

// Axis labels: a generic map's keys and units; a speed axis in each panel's speeds.
void label_axes(const MapSpec& spec, const MapGrid& grid, MapPicture& pic) {
  if (spec.is_generic()) {
    pic.x_label = key_label(spec.generic[0].key);
    pic.y_label = key_label(spec.generic[1].key);
    return;
  }
  if (spec.speed_reference_gravity_mps2 <= 0) return;
  pic.x_label = "launch speed v  [m/s]";
  for (std::size_t g = 0; g < grid.n_gravity(); ++g) {
    std::vector<double> v;
    for (double fr : grid.froude()) v.push_back(speed_from_froude(fr, grid.gravities()[g], spec.base.projectile.radius_m));
    pic.x_values.push_back(std::move(v));
  }
}

// Progress lines: one for a full map, one per refinement level for an adaptive map.
struct ProgressSink {
  bool enabled = false;
  std::unique_ptr<Progress> bar;
  void start(const std::string& label, std::size_t n) {
    if (bar) bar->finish();
    bar = std::make_unique<Progress>(label, n, enabled);
  }
  void advance() {
    if (bar) bar->advance();
  }
};

void write_pictures(const MapCliOptions& o, const MapSpec& spec, const MapGrid& grid, const MapResult& result,
                    const MapStats& stats) {
  MapPicture pic{&grid, &result.codes, {}, heading(spec, grid, stats)};
  for (std::size_t g = 0; g < grid.n_gravity(); ++g) pic.panel_titles.push_back(panel_title(spec, g));
  label_axes(spec, grid, pic);
  write_map_png(out_path(o, "map.png"), pic);
  write_map_svg(out_path(o, "map.svg"), pic);
}

std::string slurp_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Under MPI every rank collected the paths of its own cases: the other ranks write theirs beside
// the outputs and rank 0 merges them.
void gather_paths(const MapCliOptions& o, const MpiSession& mpi, PathStore& paths, const PathPlan& plan) {
  if (!mpi.active()) return;
  const auto rank_file = [&](int r) { return out_path(o, ("map_trajectories.rank" + std::to_string(r) + ".json").c_str()); };
  if (mpi.rank() != 0) write_file_atomic(rank_file(mpi.rank()), paths_to_json(paths, plan, true).dump());
  mpi.barrier();
  if (mpi.rank() != 0) return;
  for (int r = 1; r < mpi.size(); ++r) {
    PathPlan p;
    bool exact = true;
    paths_from_json(nlohmann::json::parse(slurp_file(rank_file(r))), rank_file(r), paths, p, exact);
    std::filesystem::remove(rank_file(r));
  }
}

void write_page(const MapCliOptions& o, const PathStore& paths, const PathPlan& plan) {
  write_file_atomic(out_path(o, "map_trajectories.json"), paths_to_json(paths, plan, true).dump() + "\n");
  write_map_page({o.job.out_dir}, out_path(o, "map.html"));
}

int run_map(const MapCliOptions& o, const MpiSession& mpi) {
  const bool writer = mpi.rank() == 0;
  const nlohmann::json root = load_config(o.job);
  const std::string config_dir = std::filesystem::path(o.job.config).parent_path().string();
  const MapSpec spec = read_map_config(root, config_dir, o.force);
  const MapGrid grid = map_grid(spec);
  dry_run_point(o.job.dry_run, [&] {
    return std::to_string(grid.size()) + " map cells (" + std::to_string(grid.n_angle()) + " angles x " +
           std::to_string(grid.n_froude()) + " Fr x " + std::to_string(grid.n_gravity()) + " gravities, " +
           to_string(spec.refine.mode) + ")";
  });
  const std::size_t threads = o.threads > 0 ? o.threads : default_thread_count();

  ProgressSink progress;
  progress.enabled = writer && progress_enabled(o.job);
  MapJobOptions job_options;
  job_options.out_dir = o.job.out_dir;
  job_options.resume = o.resume;
  job_options.writer = writer;
  job_options.batch_started = [&progress](const std::string& label, std::size_t n) { progress.start(label, n); };
  job_options.case_finished = [&progress] { progress.advance(); };
  MapJob job(spec, job_options);

  const bool html = o.html && !spec.is_generic();  // the page shows Fr x angle maps only
  // Paths of the first gravity serve them all: the solver is Froude-exact.
  const PathPlan plan = path_plan(grid.n_angle(), grid.n_froude(), 1);
  PathStore paths;
  std::unique_ptr<CaseRunner> runner = make_distributed_runner(
      std::make_unique<ThreadRunner>(job.evaluator_factory(html ? &paths : nullptr, plan), threads, &cli_cancel_token()),
      mpi);
  const MapResult result = job.solve(*runner);
  if (progress.bar) progress.bar->finish();
  if (html) gather_paths(o, mpi, paths, plan);
  if (!writer) return kExitOk;

  const MapStats stats =
      job.finish_outputs(result, MapRunInfo{threads, static_cast<std::size_t>(mpi.size()), o.resume});
  if (o.pictures) write_pictures(o, spec, grid, result, stats);
  if (html) write_page(o, paths, plan);
  job.remove_checkpoint();
  if (!o.job.quiet) print_summary(spec, grid, result, stats, o);
  return kExitOk;
}

int run_map_guarded(const MapCliOptions& o) {
  const InterruptScope on_sigint;  // SIGINT/SIGTERM while solving: stop cleanly (cli_interrupt.hpp)
  MpiSession mpi;
  const int code = guarded_job(o.job.config, "map", [&] { return run_map(o, mpi); });
  if (code != kExitOk && mpi.active()) mpi.abort(code);
  return code;
}

}  // namespace

void add_map_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<MapCliOptions>();
  CLI::App* cmd = app.add_subcommand("map", "Behaviour map over Fr x angle (or any two numeric config keys) x gravities: map.csv, map.json, map.png, map.svg");
  cmd->footer(
      "Examples:\n  drft map data/configs/paper_map.json -o out/paper_map\n"
      "  drft map data/configs/paper_map.json --set map.refine.mode=adaptive --threads 2\n"
      "  mpirun -np 4 drft map data/configs/paper_map.json -o out/paper_map\n"
      "  drft map data/configs/lambda_map.json -o out/lambda_map   (map.axes: medium.lambda x launch.froude)\n"
      "Exit status: 0 map written (failed cases are reported in map.csv / map.json), 2 bad usage or config, "
      "3 runtime failure.");
  add_job_options(*cmd, opts->job, "out/map", "map.froude.count=21");
  cmd->add_option("--threads", opts->threads, "Worker threads per process (default: hardware concurrency)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--resume", opts->resume, "Continue from DIR/map.checkpoint left by an interrupted run");
  cmd->add_flag("--force", opts->force, "Allow maps of more than 1e7 cells");
  cmd->add_flag("!--no-pictures", opts->pictures, "Skip map.png and map.svg");
  cmd->add_flag("!--no-html", opts->html, "Skip map_trajectories.json and the explorer page map.html");
  cmd->callback([opts, &exit_code]() { exit_code = run_map_guarded(*opts); });
}

}  // namespace drft::cli
