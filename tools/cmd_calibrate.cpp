// drft calibrate CONFIG.json [-o MEDIUM.json] [--work DIR] [--threads N] [--resume]:
// DEM plate intrusions -> alpha(beta, gamma) and lambda -> a medium file
// (docs/calibration.md). The work directory holds the beds, one results file
// per plate run (runs/, used by --resume), calibration.json, the raw table and
// the plots.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "calibrate_plots.hpp"
#include "cli_common.hpp"
#include "cli_interrupt.hpp"
#include "commands.hpp"
#include "drft/calibration/job.hpp"
#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/progress.hpp"

namespace drft::cli {

namespace {

using namespace drft::calibration;
using nlohmann::json;

struct CalibrateOptions {
  std::string config;
  std::string medium_out;  // -o: the medium file (default WORK/medium.json)
  std::string work_dir;    // --work (default out/calibrate_<name>)
  std::vector<std::string> sets;
  std::vector<std::string> unsets;
  bool dry_run = false;
  int threads = 0;         // 0: hardware concurrency
  bool resume = false;
  bool quiet = false;
  bool progress = false;
};

void print_summary(const JobResult& done, const calibration::JobOptions& job) {
  const Calibration& cal = done.calibration;
  const BedStats& main_stats = done.main_bed;
  std::printf("alpha_z(0, 90 deg) = %.4g +- %.2g N/m^3 (measured); zeta0 = %.4g +- %.2g kg/m^3 (generic fit, R^2 z %.3f, "
              "x %.3f); zeta0/(rho g) per g: zeta0/rho = %.3g (rho = %.4g kg/m^3)\n",
              cal.alpha_z_0_90_npm3, cal.alpha_z_0_90_se_npm3, cal.generic.zeta0_kgpm3, cal.generic.zeta0_se_kgpm3,
              cal.generic.r2_z, cal.generic.r2_x, cal.generic.zeta0_kgpm3 / main_stats.bulk_density_kgpm3,
              main_stats.bulk_density_kgpm3);
  if (cal.lambda.valid) {
    std::printf("lambda = %.4g +- %.2g (R^2 %.3f, %zu runs)\n", cal.lambda.lambda, cal.lambda.lambda_se, cal.lambda.r2,
                cal.lambda_runs.size());
  }
  std::printf("  wrote %s and %s/{calibration.json,alpha_table.csv,force_depth.png,alpha_fit.png} (%.0f s)\n",
              done.medium_path.c_str(), job.work_dir.c_str(), done.wall_seconds);
}

int run_calibrate(const CalibrateOptions& opts) {
  json root = load_json_file(opts.config);
  apply_command_line(root, opts.sets, opts.unsets);
  const std::string config_dir = std::filesystem::path(opts.config).parent_path().string();
  const CalibrationSpec spec = read_calibration_spec(root, config_dir);
  dry_run_point(opts.dry_run, [&] { return "calibration " + spec.name; });
  calibration::JobOptions job;
  job.work_dir = opts.work_dir.empty() ? default_work_dir(spec) : opts.work_dir;
  job.medium_path = opts.medium_out.empty() ? job.work_dir + "/medium.json" : opts.medium_out;
  if (std::filesystem::is_directory(job.medium_path)) {
    throw ConfigError("-o", "-o " + job.medium_path + ": is a directory; drft calibrate -o names the medium FILE to "
                            "write, e.g. -o " + (std::filesystem::path(job.medium_path) / "medium.json").string());
  }
  job.threads = opts.threads;
  job.resume = opts.resume;
  job.cancel = &cli_cancel_token();  // SIGINT/SIGTERM (cli_interrupt.hpp); finished beds and runs stay for --resume
  job.note = [&opts](const std::string& s) {
    if (!opts.quiet) std::fprintf(stderr, "%s\n", s.c_str());
  };
  const bool show = !opts.quiet && (opts.progress || stderr_is_terminal());
  constexpr std::size_t kTicks = 1000;
  std::unique_ptr<Progress> bar;
  job.runs_started = [&](std::size_t) { bar = std::make_unique<Progress>("plate runs", kTicks, show); };
  job.run_done = [&](const RunResult& r, double done, double total) {
    bar->update(static_cast<std::size_t>(kTicks * done / std::max(total, 1.0)));
    if (!show && !opts.quiet) {
      std::fprintf(stderr, "  %-28s %s %6.1f s  (%.0f %% of the work)\n", r.spec.id.c_str(),
                   r.from_cache ? "cached" : "ran   ", r.wall_seconds, 100.0 * done / std::max(total, 1.0));
    }
  };
  const JobResult done = run_calibration_job(spec, job);
  if (bar) bar->finish();
  const Calibration& cal = done.calibration;
  plot_force_depth(cal, spec, job.work_dir + "/force_depth.png");
  plot_alpha_fit(cal, spec, job.work_dir + "/alpha_fit.png");
  if (!opts.quiet) print_summary(done, job);
  return kExitOk;
}

}  // namespace

void add_calibrate_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "DEM plate intrusions -> alpha(beta, gamma) and lambda -> a medium file (docs/calibration.md)");
  cmd->add_option("CONFIG", opts->config, "Calibration config (data/configs/calibrate_*.json)")->required();
  cmd->add_option("-o,--out", opts->medium_out,
                  "Medium FILE to write (default: WORK/medium.json); unlike run, map and dem, -o here names a "
                  "file, not a directory");
  cmd->add_option("--work", opts->work_dir, "Work directory: beds, runs/, calibration.json, plots "
                                            "(default: out/calibrate_<name>)");
  add_override_options(*cmd, opts->sets, opts->unsets, "plate.speed_mps=0.003");
  cmd->add_option("-j,--threads", opts->threads, "Threads over the independent plate runs (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", opts->resume, "Reuse beds and plate runs already in WORK with the same settings");
  cmd->add_flag("-q,--quiet", opts->quiet, "No progress or summary output");
  cmd->add_flag("--progress", opts->progress, "Show the progress bar even when stderr is not a terminal");
  cmd->add_flag("--dry-run", opts->dry_run, "Read and check the config, say what would run, run and write nothing");
  cmd->footer(
      "Example:\n  drft calibrate data/configs/calibrate_quick.json -o out/medium_quick.json --resume\n"
      "  (the shipped data/media/dem2d_sphere.json is the output of calibrate_sphere.json; do not overwrite it)\n"
      "Exit status: 0 success, 2 bad usage or config (the message names the JSON path), 3 runtime failure.");
  cmd->callback([opts, &exit_code]() {
    const InterruptScope on_sigint;  // SIGINT/SIGTERM stop the calibration cleanly (cli_interrupt.hpp)
    exit_code = guarded_job(opts->config, "calibrate", [&] { return run_calibrate(*opts); });
  });
}

}  // namespace drft::cli
