// drft calibrate CONFIG.json [-o MEDIUM.json] [--work DIR] [--threads N] [--resume]:
// DEM plate intrusions -> alpha(beta, gamma) and lambda -> a medium file
// (docs/calibration.md). The work directory holds the beds, one results file
// per plate run (runs/, used by --resume), calibration.json, the raw table and
// the plots.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "calibrate_analysis.hpp"
#include "calibrate_plots.hpp"
#include "calibrate_runs.hpp"
#include "calibrate_spec.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/progress.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/time_step.hpp"
#include "drft/solver/medium.hpp"

namespace drft::cli {

namespace {

using namespace drft::cli::calibrate;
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

void note(const CalibrateOptions& o, const std::string& s) {
  if (!o.quiet) std::fprintf(stderr, "%s\n", s.c_str());
}

// A bed cached in the work directory under `stem`.bed with `stem`.key.json holding
// what it was made from; with --resume an existing bed with the same key is reused.
bool load_cached_bed(const std::string& stem, const json& key, bool resume, dem::Bed& bed) {
  if (!resume) return false;
  std::ifstream in(stem + ".key.json");
  if (!in || !std::filesystem::exists(stem + ".bed")) return false;
  try {
    if (json::parse(in) != key) return false;
  } catch (const std::exception&) {
    return false;
  }
  bed = dem::load_bed(stem + ".bed");
  return true;
}

void store_bed(const std::string& stem, const json& key, const dem::Bed& bed) {
  dem::save_bed(bed, stem + ".bed");
  write_file_atomic(stem + ".key.json", key.dump(2) + "\n");
}

dem::Bed build_deposit(const dem::DepositSpec& d, const dem::ContactLaw& law, const CalibrateOptions& o,
                       const std::string& label) {
  const auto t0 = std::chrono::steady_clock::now();
  dem::SettleReport rep;
  dem::Bed bed = dem::build_bed(d, law, &rep);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s bed: %d grains, %.4g m wide, settled in %.3g s simulated (%.0f s wall)%s",
                label.c_str(), d.grain_count, d.width_m, rep.time_s, s,
                rep.converged ? "" : " (kinetic-energy threshold NOT reached)");
  note(o, buf);
  if (rep.max_overlap_over_diameter > 0.01) {
    std::snprintf(buf, sizeof buf, "warning: %s bed: largest overlap %.2g %% of d (> 1 %%)", label.c_str(),
                  100.0 * rep.max_overlap_over_diameter);
    note(o, buf);
  }
  bed.info["settle"] = {{"time_s", rep.time_s}, {"steps", rep.steps}, {"converged", rep.converged},
                        {"max_overlap_over_diameter", rep.max_overlap_over_diameter}};
  return bed;
}

int run_calibrate(const CalibrateOptions& opts) {
  const auto wall_start = std::chrono::steady_clock::now();
  json root = load_json_file(opts.config);
  apply_command_line(root, opts.sets, opts.unsets);
  const std::string config_dir = std::filesystem::path(opts.config).parent_path().string();
  const CalibrationSpec spec = read_calibration_spec(root, config_dir);
  dry_run_point(opts.dry_run, [&] { return "calibration " + spec.name; });
  const dem::ContactLaw law = dem::make_contact_law(spec.bed.contact);
  const std::string work = opts.work_dir.empty() ? "out/calibrate_" + spec.name : opts.work_dir;
  const std::string medium_path = opts.medium_out.empty() ? work + "/medium.json" : opts.medium_out;
  if (std::filesystem::is_directory(medium_path)) {
    throw ConfigError("-o", "-o " + medium_path + ": is a directory; drft calibrate -o names the medium FILE to "
                            "write, e.g. -o " + (std::filesystem::path(medium_path) / "medium.json").string());
  }
  ensure_directory(work);
  ensure_directory(work + "/runs");
  const int threads = opts.threads > 0 ? opts.threads : std::max(1u, std::thread::hardware_concurrency());

  // --- beds ----------------------------------------------------------------
  dem::Bed main;
  const json main_key = {{"bed", spec.bed_config}};
  if (load_cached_bed(work + "/bed_main", main_key, opts.resume, main)) {
    note(opts, "main bed: reusing " + work + "/bed_main.bed");
  } else {
    main = build_deposit(spec.bed.deposit, law, opts, "main");
    main.info["contact"] = dem::to_json(spec.bed.contact);
    store_bed(work + "/bed_main", main_key, main);
  }
  std::unique_ptr<dem::Bed> wide, gbed;
  if (spec.wall_check) {
    wide = std::make_unique<dem::Bed>();
    const json key = {{"bed", spec.bed_config}, {"width_factor", spec.wall_width_factor}};
    if (load_cached_bed(work + "/bed_wide", key, opts.resume, *wide)) {
      note(opts, "wide bed: reusing " + work + "/bed_wide.bed");
    } else {
      dem::DepositSpec d = spec.bed.deposit;
      d.width_m *= spec.wall_width_factor;
      d.grain_count = static_cast<int>(std::lround(d.grain_count * spec.wall_width_factor));
      *wide = build_deposit(d, law, opts, "wide");
      store_bed(work + "/bed_wide", key, *wide);
    }
  }
  if (spec.gravity.enabled) {
    gbed = std::make_unique<dem::Bed>();
    const json key = {{"bed", spec.bed_config}, {"gravity_mps2", spec.gravity.gravity_mps2}};
    if (load_cached_bed(work + "/bed_gravity", key, opts.resume, *gbed)) {
      note(opts, "gravity bed: reusing " + work + "/bed_gravity.bed");
    } else {
      *gbed = main;
      const dem::TimeStepChoice ts = dem::choose_time_step(law, gbed->grains, 0.1, 0.0);
      dem::SettleSpec relax;
      relax.ke_fraction = 1e-4;
      relax.min_time_s = 9000 * ts.dt_s;
      relax.max_time_s = 2.0;
      const dem::SettleReport rep = dem::regravitate_bed(*gbed, law, spec.gravity.gravity_mps2, relax, ts.dt_s);
      char buf[200];
      std::snprintf(buf, sizeof buf, "gravity bed: relaxed at %.4g m/s^2 for %.3g s%s", spec.gravity.gravity_mps2,
                    rep.time_s, rep.converged ? "" : " (kinetic-energy threshold NOT reached)");
      note(opts, buf);
      store_bed(work + "/bed_gravity", key, *gbed);
    }
  }

  // --- runs ----------------------------------------------------------------
  const std::vector<RunSpec> specs = plan_all_runs(spec, main, wide.get(), gbed.get(), law);
  double total_steps = 0.0;
  for (const auto& s : specs) total_steps += s.estimated_steps;
  {
    char buf[200];
    std::snprintf(buf, sizeof buf, "calibrate: %zu plate runs, %.3g M steps on %zu grains (main bed), %d threads",
                  specs.size(), total_steps * 1e-6, main.grains.size(), threads);
    note(opts, buf);
  }
  const bool show = !opts.quiet && (opts.progress || stderr_is_terminal());
  constexpr std::size_t kTicks = 1000;
  Progress bar("plate runs", kTicks, show);
  const dem::Bed* beds[3] = {&main, wide.get(), gbed.get()};
  const std::vector<RunResult> results = run_all(
      specs, beds, law, threads, opts.resume, work + "/runs", [&](const RunResult& r, double done, double total) {
        bar.update(static_cast<std::size_t>(kTicks * done / std::max(total, 1.0)));
        if (!show && !opts.quiet) {
          std::fprintf(stderr, "  %-28s %s %6.1f s  (%.0f %% of the work)\n", r.spec.id.c_str(),
                       r.from_cache ? "cached" : "ran   ", r.wall_seconds, 100.0 * done / std::max(total, 1.0));
        }
      });
  bar.finish();

  // --- analysis and outputs -------------------------------------------------
  const BedStats main_stats = bed_stats(main);
  std::unique_ptr<BedStats> wide_stats, g_stats;
  if (wide) wide_stats = std::make_unique<BedStats>(bed_stats(*wide));
  if (gbed) g_stats = std::make_unique<BedStats>(bed_stats(*gbed));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const Calibration cal = analyse(spec, results, main_stats, wide_stats.get(), g_stats.get(), wall);

  const std::filesystem::path mp(medium_path);
  if (mp.has_parent_path()) ensure_directory(mp.parent_path().string());
  write_file_atomic(medium_path, medium_to_json(cal.medium).dump(2) + "\n");
  write_file_atomic(work + "/medium.json", medium_to_json(cal.medium).dump(2) + "\n");
  if (cal.has_table_medium) {
    write_file_atomic(work + "/alpha_table_medium.json", medium_to_json(cal.table_medium).dump(2) + "\n");
  }
  write_file_atomic(work + "/alpha_table.csv", table_csv(cal));
  write_file_atomic(work + "/calibration.json", cal.calibration_json.dump(2) + "\n");
  plot_force_depth(cal, spec, work + "/force_depth.png");
  plot_alpha_fit(cal, spec, work + "/alpha_fit.png");

  if (!opts.quiet) {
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
                medium_path.c_str(), work.c_str(), wall);
  }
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
      "  (the shipped data/media/dem2d_default.json is the output of calibrate_default.json; do not overwrite it)\n"
      "Exit status: 0 success, 2 bad usage or config (the message names the JSON path), 3 runtime failure.");
  cmd->callback([opts, &exit_code]() { exit_code = guarded_job(opts->config, "calibrate", [&] { return run_calibrate(*opts); }); });
}

}  // namespace drft::cli
