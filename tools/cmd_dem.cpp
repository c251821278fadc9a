// drft dem bed|impact|intrude CONFIG.json [-o DIR] [--set KEY=VALUE]...: single DEM jobs.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "cli_interrupt.hpp"
#include "commands.hpp"
#include "drft/common/error.hpp"
#include "drft/common/progress.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/dem/dem_jobs.hpp"

namespace drft::cli {

namespace {

using namespace drft::dem;

std::string config_dir(const JobOptions& o) { return std::filesystem::path(o.config).parent_path().string(); }

// The progress lines of a DEM job: one per phase, simulated time against the limit a run usually
// stops well before (settle, relax, impact), or an intruder's travel against its total.
struct PhaseBars {
  bool enabled = false;
  std::unique_ptr<Progress> bar;
  void update(const char* phase, double done, double total) {
    if (!bar || bar->label() != phase) {
      if (bar) bar->finish();
      const bool travel = std::string(phase) == "intrude";
      bar = std::make_unique<Progress>(phase, travel ? ProgressQuantity{"travel", "m", false}
                                                     : ProgressQuantity{"sim time", "s", true}, enabled);
    }
    bar->update_quantity(done, total);
  }
  void finish() {
    if (bar) bar->finish();
  }
};

// The library's options of a job run from the command line: its output directory, the CLI's cancel
// token (SIGINT/SIGTERM, cli_interrupt.hpp), progress lines and warnings on stderr.
DemJobOptions job_options(const JobOptions& opts, PhaseBars& bars) {
  DemJobOptions o;
  o.out_dir = opts.out_dir;
  o.cancel = &cli_cancel_token();
  bars.enabled = progress_enabled(opts);
  o.progress = [&bars](const char* phase, double done, double total) { bars.update(phase, done, total); };
  o.warn = [quiet = opts.quiet](const std::string& w) {
    if (!quiet) std::fprintf(stderr, "warning: %s\n", w.c_str());
  };
  return o;
}

int run_bed(const JobOptions& opts) {
  const BedJob job = read_bed_job(load_config(opts), config_dir(opts));
  const ContactLaw law = make_contact_law(job.contact);
  prepare_bed_job(job, law);
  dry_run_point(opts.dry_run, [&] {
    return job.import_path.empty() ? "a bed of " + std::to_string(job.deposit.grain_count) + " grains"
                                   : "a bed imported from " + job.import_path;
  });
  PhaseBars bars;
  const BedJobRun run = run_bed_job_to_files(job, law, job_options(opts, bars));
  bars.finish();
  if (!opts.quiet) {
    const Bed& bed = run.bed;
    const nlohmann::json& settle = run.summary.at("settle");
    std::printf("bed: %zu grains, %.4g m wide, %.4g m deep, packing fraction %.4f, settled in %.3g s (%lld steps)\n",
                bed.grains.size(), bed.walls.width_m(), bed.walls.floor_z_m, run.packing_fraction,
                settle.at("time_s").get<double>(), settle.at("steps").get<long long>());
    std::printf("  wrote %s and %s/summary.json\n", run.bed_path.c_str(), opts.out_dir.c_str());
  }
  return kExitOk;
}

std::string dry_run_words(const Bed& bed) { return "a DEM run on " + std::to_string(bed.grains.size()) + " grains"; }

int run_impact_cmd(const JobOptions& opts) {
  const ImpactJob job = read_impact_job(load_config(opts), config_dir(opts));
  const ContactLaw law = make_contact_law(job.contact);
  nlohmann::json summary = {{"command", "dem impact"}};
  Bed bed = prepare_impact_job(job, law, summary);
  dry_run_point(opts.dry_run, [&] { return dry_run_words(bed); });
  const std::size_t grains = bed.grains.size();
  PhaseBars bars;
  const ImpactJobRun run = run_impact_job(job, law, std::move(bed), std::move(summary), job_options(opts, bars));
  bars.finish();
  if (!opts.quiet) {
    const ImpactResult& r = run.result;
    const double R = r.radius_m;
    const double particle_steps = static_cast<double>(r.steps) * static_cast<double>(grains);
    std::printf("%s (%s): Fr %.4g, %.4g deg, g %.4g m/s^2 (v0 %.4g m/s): max depth %.3f R, end t %.4g s, "
                "%lld steps on %zu grains, %.3g s wall (%.3g M particle-steps/s)\n",
                to_string(r.outcome).c_str(), r.reason.c_str(), r.froude, rad_to_deg(r.angle_rad), r.gravity_mps2,
                r.speed_mps, r.max_depth_m / R, r.end_time_s, static_cast<long long>(r.steps), grains,
                r.wall_seconds, r.wall_seconds > 0 ? particle_steps / r.wall_seconds * 1e-6 : 0.0);
    std::printf("  wrote %s/summary.json, %s/trajectory.csv", opts.out_dir.c_str(), opts.out_dir.c_str());
    if (run.frames > 0) std::printf(", %d frames in %s/frames", run.frames, opts.out_dir.c_str());
    std::printf("\n");
  }
  return run.clock_failure ? kExitRuntime : kExitOk;
}

int run_intrude(const JobOptions& opts) {
  const IntrudeJob job = read_intrude_job(load_config(opts), config_dir(opts));
  const ContactLaw law = make_contact_law(job.contact);
  nlohmann::json summary = {{"command", "dem intrude"}};
  Bed bed = prepare_intrude_job(job, law, summary);
  dry_run_point(opts.dry_run, [&] { return dry_run_words(bed); });
  PhaseBars bars;
  const IntrudeJobRun run = run_intrude_job(job, law, std::move(bed), std::move(summary), job_options(opts, bars));
  bars.finish();
  const IntrusionResult& r = run.result;
  if (!opts.quiet) {
    const auto& last = r.samples.back();
    std::printf("intrude (%s): %zu samples, final depth %.4g m, force (%.4g, %.4g) N per metre of thickness, %lld steps, %.3g s wall\n",
                job.plate ? "plate" : "disc", r.samples.size(), last.depth_m, last.fx_npm, last.fz_npm,
                static_cast<long long>(r.steps), r.wall_seconds);
    std::printf("  wrote %s/summary.json and %s/force_log.csv\n", opts.out_dir.c_str(), opts.out_dir.c_str());
  }
  return kExitOk;
}

void add_job(CLI::App& parent, const char* name, const char* help, const char* footer, const char* set_example,
             int (*body)(const JobOptions&), int& exit_code) {
  auto opts = std::make_shared<JobOptions>();
  CLI::App* cmd = parent.add_subcommand(name, help);
  cmd->footer(footer);
  add_job_options(*cmd, *opts, std::string("out/dem_") + name, set_example);
  cmd->callback([opts, body, name, &exit_code]() {
    const InterruptScope on_sigint;  // SIGINT/SIGTERM stop the run cleanly (cli_interrupt.hpp)
    exit_code = guarded_job(opts->config, std::string("dem ") + name, [&] { return body(*opts); });
  });
}

}  // namespace

void add_dem_command(CLI::App& app, int& exit_code) {
  CLI::App* dem = app.add_subcommand("dem", "2D DEM jobs: build a bed, impact it, or drive an intruder through it");
  dem->require_subcommand(1);
  add_job(*dem, "bed", "Deposit (or import) and settle a bed: bed file + summary.json",
          "Example:\n  drft dem bed data/configs/dem_bed.json -o out/bed\n"
          "Exit status: 0 success, 2 bad usage or config, 3 runtime failure.",
          "grains.count=500", &run_bed, exit_code);
  add_job(*dem, "impact", "Launch the projectile into a bed: trajectory.csv + summary.json (+ frames)",
          "Example:\n  drft dem impact data/configs/dem_impact.json -o out/impact --set launch.froude=5\n"
          "Exit status: 0 success (any outcome), 2 bad usage or config, 3 runtime failure.",
          "launch.froude=5", &run_impact_cmd, exit_code);
  add_job(*dem, "intrude", "Drive a plate or disc through a bed: force_log.csv + summary.json",
          "Example:\n  drft dem intrude data/configs/dem_intrude.json -o out/intrude\n"
          "Exit status: 0 success, 2 bad usage or config, 3 runtime failure.",
          "plate.speed_mps=0.02", &run_intrude, exit_code);
  add_dem_map_command(*dem, exit_code);
  add_dem_lammps_commands(*dem, exit_code);
}

}  // namespace drft::cli
