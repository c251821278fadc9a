// drft dem bed|impact|intrude CONFIG.json [-o DIR] [--set KEY=VALUE]...: single DEM jobs.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/file_provenance.hpp"
#include "drft/common/interrupt.hpp"
#include "drft/common/metadata.hpp"
#include "drft/common/progress.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/bed_job.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/dem/dem_output.hpp"
#include "drft/dem/time_step.hpp"
#include "drft/dem/work_bounds.hpp"

namespace drft::cli {

namespace {

using namespace drft::dem;

std::string config_dir(const JobOptions& o) { return std::filesystem::path(o.config).parent_path().string(); }

// DEM runs report simulated time against a limit they usually stop well before (settle, relax, impact),
// or an intruder's travel against its total.
ProgressQuantity sim_time() { return {"sim time", "s", true}; }
ProgressQuantity travel() { return {"travel", "m", false}; }

// A ProgressFn drawing a Progress line. The DEM loops call it every 1000 steps (or settle check), so it
// is also where SIGINT/SIGTERM stops them (interrupt.hpp).
ProgressFn progress_fn(Progress& bar) {
  return [&bar](double done, double total) {
    throw_if_interrupted("DEM run stopped; no summary written");
    bar.update_quantity(done, total);
  };
}

FrameWriter frame_writer(const std::string& out, const OutputSpec& o) {
  FrameWriter w;
  w.dir = out + "/frames";
  w.dump = o.frames == FrameFormat::Dump || o.frames == FrameFormat::Both;
  w.vtk = o.frames == FrameFormat::Vtk || o.frames == FrameFormat::Both;
  return w;
}

void warn(const JobOptions& o, const std::string& w) {
  if (!w.empty() && !o.quiet) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

// Re-gravitate a loaded bed when the config asks for another g.
void maybe_regravitate(Bed& bed, const ContactLaw& law, const std::optional<double>& g, const SettleSpec& relax,
                       const JobOptions& opts, nlohmann::json& summary) {
  if (!g || *g == bed.gravity_mps2) return;
  const TimeStepChoice ts = choose_time_step(law, bed.grains, 0.1, 0.0);
  Progress bar("relax", sim_time(), progress_enabled(opts));
  const SettleReport rep = regravitate_bed(bed, law, *g, relax, ts.dt_s, progress_fn(bar));
  bar.finish();
  summary["regravitate"] = settle_json(rep);
  if (!rep.converged) warn(opts, "relaxation to the new gravity did not reach the kinetic-energy threshold");
}

std::string seconds(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

// Frames are bounded only when they are written.
double frame_every(const OutputSpec& o) { return o.frames == FrameFormat::None ? 0.0 : o.frame_every_s; }

// The work of `dem impact` on this bed at gravity g: the step the run will take (at the launch speed)
// over outcome.t_max_scaled.
DemWork impact_work(const Bed& bed, const ContactLaw& law, const ImpactJob& job, double g) {
  const ImpactSpec& s = job.impact;
  const double R = s.projectile.radius_m;
  const double v = s.launch.speed_mps ? *s.launch.speed_mps : *s.launch.froude * std::sqrt(g * R);
  DemWork w;
  w.dt_s = choose_time_step(law, bed.grains, v, s.dt_s, s.steps_per_contact).dt_s;
  w.duration_s = s.outcome.t_max_scaled * time_scale(g, R);
  char buf[96];
  std::snprintf(buf, sizeof buf, "outcome.t_max_scaled %.3g (%s)", s.outcome.t_max_scaled, seconds(w.duration_s).c_str());
  w.duration = buf;
  w.sample_every_steps = s.sample_every_steps;
  w.frame_every_s = frame_every(job.output);
  return w;
}

// The work of `dem intrude`: the drive over its travel at its speed.
DemWork intrude_work(const Bed& bed, const ContactLaw& law, const IntrudeJob& job) {
  const double travel = job.plate ? job.plate_spec.travel_m : job.disc_spec.travel_m;
  const double speed = job.plate ? job.plate_spec.speed_mps : job.disc_spec.speed_mps;
  const double dt = job.plate ? job.plate_spec.dt_s : job.disc_spec.dt_s;
  const double spc = job.plate ? job.plate_spec.steps_per_contact : job.disc_spec.steps_per_contact;
  DemWork w;
  w.dt_s = choose_time_step(law, bed.grains, std::max(10.0 * speed, 0.01), dt, spc).dt_s;
  w.duration_s = travel / speed;
  w.duration = (job.plate ? "plate" : "disc") + std::string(".travel_m / speed_mps (") + seconds(w.duration_s) + ")";
  w.sample_every_steps = job.output.sample_every_steps;
  w.frame_every_s = frame_every(job.output);
  return w;
}

// The work of `dem bed`: settling (and relaxing) for at most their max_time_s.
DemWork bed_work(const BedJob& job, const ContactLaw& law) {
  DemWork w;
  w.dt_s = deposit_time_step_s(job.deposit, law);
  w.duration_s = job.deposit.settle.max_time_s + (job.regravitate ? job.regravitate->settle.max_time_s : 0.0);
  w.duration = "settle.max_time_s" + std::string(job.regravitate ? " + regravitate.relax.max_time_s" : "") + " (" +
               seconds(w.duration_s) + ")";
  return w;
}

// The common start of `dem impact` and `dem intrude`: the job's bed loaded, the job's work bounded
// (`check`), the bed re-gravitated when the config asks for another g, the output directory made, and
// frame output wired into the callbacks.
template <class Job, class Callbacks, class Check>
Bed prepare_run(const Job& job, const ContactLaw& law, const JobOptions& opts, nlohmann::json& summary,
                FrameWriter& fw, Callbacks& cb, const Check& check) {
  Bed bed = load_bed(job.bed_path);
  summary["bed_file"] = to_json(file_provenance(job.bed_path_given, job.bed_path));
  check(bed);
  dry_run_point(opts.dry_run, [&] { return "a DEM run on " + std::to_string(bed.grains.size()) + " grains"; });
  ensure_directory(opts.out_dir);
  maybe_regravitate(bed, law, job.gravity_mps2, job.relax, opts, summary);
  fw = frame_writer(opts.out_dir, job.output);
  if (job.output.frame_every_s > 0.0 && job.output.frames != FrameFormat::None) {
    cb.frame = [&fw](const Simulation& s) { fw.write(s); };
    cb.frame_every_s = job.output.frame_every_s;
  }
  return bed;
}

int run_bed(const JobOptions& opts) {
  const BedJob job = read_bed_job(load_config(opts), config_dir(opts));
  const ContactLaw law = make_contact_law(job.contact);
  if (job.import_path.empty() || job.deposit.dt_s > 0.0) check_dem_work(bed_work(job, law), job.output.limits);
  dry_run_point(opts.dry_run, [&] {
    return job.import_path.empty() ? "a bed of " + std::to_string(job.deposit.grain_count) + " grains"
                                   : "a bed imported from " + job.import_path;
  });
  ensure_directory(opts.out_dir);
  nlohmann::json summary = {{"command", "dem bed"}};
  std::unique_ptr<Progress> bar;
  const BedJobResult made = run_bed_job(job, law, [&](const char* phase, double done, double total) {
    if (!bar || bar->label() != phase) bar = std::make_unique<Progress>(phase, sim_time(), progress_enabled(opts));
    progress_fn(*bar)(done, total);
  });
  if (bar) bar->finish();
  const Bed& bed = made.bed;
  const SettleReport& rep = made.settle;
  warn(opts, rep.warning);
  if (!rep.converged) warn(opts, "settling did not reach the kinetic-energy threshold within settle.max_time_s");
  summary["settle"] = settle_json(rep);
  if (rep.max_overlap_over_diameter > 0.01) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "largest overlap is %.2g %% of the mean grain diameter (> 1 %%): the bed is too soft; raise "
                  "contact.youngs_modulus_pa (see docs/dem.md, \"Stiffness and the unit-thickness convention\")",
                  100.0 * rep.max_overlap_over_diameter);
    warn(opts, buf);
  }
  if (made.regravitate) summary["regravitate"] = settle_json(*made.regravitate);
  const std::string bed_path = opts.out_dir + "/" + job.bed_file;
  save_bed(bed, bed_path);
  const double d_mean = 2.0 * bed.grains.mean_radius();
  const double phi = packing_fraction(bed, 3.0 * d_mean);
  summary["bed"] = {{"file", bed_path},
                    {"grains", bed.grains.size()},
                    {"width_m", bed.walls.width_m()},
                    {"depth_m", bed.walls.floor_z_m - bed.surface_z_m},
                    {"mean_diameter_m", d_mean},
                    {"mass_model", to_string(bed.mass_model)},
                    {"thickness_m", bed.thickness_m},
                    {"gravity_mps2", bed.gravity_mps2},
                    {"packing_fraction", phi},
                    {"contacts", bed.contacts.pairs.size()},
                    {"wall_contacts", bed.contacts.walls.size()}};
  summary["config"] = job.resolved;
  summary["metadata"] = run_metadata();
  // dem bed writes no frames while settling; a positive output.frame_every_s asks for the settled bed's
  // frame, and 0 (the default) writes none, as in dem impact and dem intrude.
  if (frame_every(job.output) > 0.0) {
    FrameWriter fw = frame_writer(opts.out_dir, job.output);
    fw.write(make_simulation(bed, law, rep.dt_s));
  }
  write_file_atomic(opts.out_dir + "/summary.json", summary.dump(2) + "\n");
  if (!opts.quiet) {
    std::printf("bed: %zu grains, %.4g m wide, %.4g m deep, packing fraction %.4f, settled in %.3g s (%lld steps)\n",
                bed.grains.size(), bed.walls.width_m(), bed.walls.floor_z_m, phi, rep.time_s,
                static_cast<long long>(rep.steps));
    std::printf("  wrote %s and %s/summary.json\n", bed_path.c_str(), opts.out_dir.c_str());
  }
  return kExitOk;
}

int run_impact_cmd(const JobOptions& opts) {
  const ImpactJob job = read_impact_job(load_config(opts), config_dir(opts));
  const ContactLaw law = make_contact_law(job.contact);
  nlohmann::json summary = {{"command", "dem impact"}};
  FrameWriter fw;
  ImpactCallbacks cb;
  const Bed bed = prepare_run(job, law, opts, summary, fw, cb, [&](const Bed& b) {
    check_impact_preconditions(b, law, job.impact);
    check_dem_work(impact_work(b, law, job, job.gravity_mps2.value_or(b.gravity_mps2)), job.output.limits);
  });
  Progress bar("impact", sim_time(), progress_enabled(opts));
  cb.progress = progress_fn(bar);
  const ImpactResult r = run_impact(bed, law, job.impact, cb);
  bar.finish();
  warn(opts, r.dt_warning);
  write_trajectory_csv(opts.out_dir + "/trajectory.csv", r);
  const double R = r.radius_m;
  const double particle_steps = static_cast<double>(r.steps) * static_cast<double>(bed.grains.size());
  summary.update(impact_result_json(r, bed.grains.size()));
  summary["stats"]["frames"] = fw.written;
  summary["config"] = job.resolved;
  summary["metadata"] = run_metadata();
  write_file_atomic(opts.out_dir + "/summary.json", summary.dump(2) + "\n");
  if (!opts.quiet) {
    std::printf("%s (%s): Fr %.4g, %.4g deg, g %.4g m/s^2 (v0 %.4g m/s): max depth %.3f R, end t %.4g s, "
                "%lld steps on %zu grains, %.3g s wall (%.3g M particle-steps/s)\n",
                to_string(r.outcome).c_str(), r.reason.c_str(), r.froude, rad_to_deg(r.angle_rad), r.gravity_mps2,
                r.speed_mps, r.max_depth_m / R, r.end_time_s, static_cast<long long>(r.steps), bed.grains.size(),
                r.wall_seconds, r.wall_seconds > 0 ? particle_steps / r.wall_seconds * 1e-6 : 0.0);
    std::printf("  wrote %s/summary.json, %s/trajectory.csv", opts.out_dir.c_str(), opts.out_dir.c_str());
    if (fw.written > 0) std::printf(", %d frames in %s", fw.written, fw.dir.c_str());
    std::printf("\n");
  }
  // A run whose clock stopped advancing is a runtime failure, not an outcome (docs/errors.md).
  return r.reason.rfind("clock", 0) == 0 ? kExitRuntime : kExitOk;
}

int run_intrude(const JobOptions& opts) {
  const IntrudeJob job = read_intrude_job(load_config(opts), config_dir(opts));
  const ContactLaw law = make_contact_law(job.contact);
  nlohmann::json summary = {{"command", "dem intrude"}};
  FrameWriter fw;
  IntrusionCallbacks cb;
  const Bed bed = prepare_run(job, law, opts, summary, fw, cb,
                              [&](const Bed& b) { check_dem_work(intrude_work(b, law, job), job.output.limits); });
  Progress bar("intrude", travel(), progress_enabled(opts));
  cb.progress = progress_fn(bar);
  const IntrusionResult r = job.plate ? run_plate_intrusion(bed, law, job.plate_spec, cb)
                                      : run_disc_intrusion(bed, law, job.disc_spec, cb);
  bar.finish();
  warn(opts, r.dt_warning);
  const double length = job.plate ? job.plate_spec.length_m : 1.0;
  write_force_log_csv(opts.out_dir + "/force_log.csv", r, length);
  summary.update(intrusion_summary_json(r, job.plate, length, bed.grains.size(), job.fit_depth_m, job.resolved));
  summary["metadata"] = run_metadata();
  write_file_atomic(opts.out_dir + "/summary.json", summary.dump(2) + "\n");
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
    const InterruptScope on_sigint;  // SIGINT/SIGTERM stop the run cleanly (interrupt.hpp)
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
