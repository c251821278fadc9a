#include "drft/dem/dem_jobs.hpp"

#include <cmath>
#include <cstdio>

#include "drft/common/atomic_file.hpp"
#include "drft/common/file_provenance.hpp"
#include "drft/common/metadata.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/dem_output.hpp"
#include "drft/dem/time_step.hpp"
#include "drft/dem/work_bounds.hpp"

namespace drft::dem {

namespace {

void warn(const DemJobOptions& o, const std::string& w) {
  if (!w.empty() && o.warn) o.warn(w);
}

// The job's progress for one phase, which is also where the cancel token stops the DEM loops.
ProgressFn phase_progress(const DemJobOptions& o, const char* phase) {
  return [&o, phase](double done, double total) {
    throw_if_cancelled(o.cancel, "DEM run stopped; no summary written");
    if (o.progress) o.progress(phase, done, total);
  };
}

std::string seconds(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

// Frames are bounded only when they are written.
double frame_every(const OutputSpec& o) { return o.frames == FrameFormat::None ? 0.0 : o.frame_every_s; }

FrameWriter frame_writer(const std::string& out, const OutputSpec& o) {
  FrameWriter w;
  w.dir = out + "/frames";
  w.dump = o.frames == FrameFormat::Dump || o.frames == FrameFormat::Both;
  w.vtk = o.frames == FrameFormat::Vtk || o.frames == FrameFormat::Both;
  return w;
}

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

// Re-gravitate a loaded bed when the job asks for another g.
void maybe_regravitate(Bed& bed, const ContactLaw& law, const std::optional<double>& g, const SettleSpec& relax,
                       const DemJobOptions& o, nlohmann::json& summary) {
  if (!g || *g == bed.gravity_mps2) return;
  const TimeStepChoice ts = choose_time_step(law, bed.grains, 0.1, 0.0);
  const SettleReport rep = regravitate_bed(bed, law, *g, relax, ts.dt_s, phase_progress(o, "relax"));
  summary["regravitate"] = settle_json(rep);
  if (!rep.converged) warn(o, "relaxation to the new gravity did not reach the kinetic-energy threshold");
}

// The run's start shared by impact and intrude: the output directory, the re-gravitated bed, and
// the frames and the progress of `phase` (with the cancel token) wired into the callbacks.
template <class Job, class Callbacks>
void start_run(const Job& job, const ContactLaw& law, Bed& bed, nlohmann::json& summary, FrameWriter& fw,
               Callbacks& cb, const DemJobOptions& o, const char* phase) {
  ensure_directory(o.out_dir);
  maybe_regravitate(bed, law, job.gravity_mps2, job.relax, o, summary);
  fw = frame_writer(o.out_dir, job.output);
  if (job.output.frame_every_s > 0.0 && job.output.frames != FrameFormat::None) {
    cb.frame = [&fw](const Simulation& s) { fw.write(s); };
    cb.frame_every_s = job.output.frame_every_s;
  }
  cb.progress = phase_progress(o, phase);
}

template <class Job>
Bed load_job_bed(const Job& job, nlohmann::json& summary) {
  Bed bed = load_bed(job.bed_path);
  summary["bed_file"] = to_json(file_provenance(job.bed_path_given, job.bed_path));
  return bed;
}

// summary.json of a finished job: the resolved config, the version metadata, written atomically.
template <class Job>
void write_summary(const Job& job, nlohmann::json& summary, const DemJobOptions& o) {
  summary["config"] = job.resolved;
  summary["metadata"] = run_metadata();
  write_file_atomic(o.out_dir + "/summary.json", summary.dump(2) + "\n");
}

void warn_soft_bed(const SettleReport& rep, const DemJobOptions& o) {
  if (rep.max_overlap_over_diameter <= 0.01) return;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "largest overlap is %.2g %% of the mean grain diameter (> 1 %%): the bed is too soft; raise "
                "contact.youngs_modulus_pa (see docs/dem.md, \"Stiffness and the unit-thickness convention\")",
                100.0 * rep.max_overlap_over_diameter);
  warn(o, buf);
}

}  // namespace

void prepare_bed_job(const BedJob& job, const ContactLaw& law) {
  if (job.import_path.empty() || job.deposit.dt_s > 0.0) check_dem_work(bed_work(job, law), job.output.limits);
}

BedJobRun run_bed_job_to_files(const BedJob& job, const ContactLaw& law, const DemJobOptions& o) {
  ensure_directory(o.out_dir);
  BedJobRun out;
  out.summary = {{"command", "dem bed"}};
  const BedJobResult made = run_bed_job(job, law, [&o](const char* phase, double done, double total) {
    phase_progress(o, phase)(done, total);
  });
  const Bed& bed = made.bed;
  const SettleReport& rep = made.settle;
  warn(o, rep.warning);
  if (!rep.converged) warn(o, "settling did not reach the kinetic-energy threshold within settle.max_time_s");
  out.summary["settle"] = settle_json(rep);
  warn_soft_bed(rep, o);
  if (made.regravitate) out.summary["regravitate"] = settle_json(*made.regravitate);
  out.bed_path = o.out_dir + "/" + job.bed_file;
  save_bed(bed, out.bed_path);
  const double d_mean = 2.0 * bed.grains.mean_radius();
  out.packing_fraction = packing_fraction(bed, 3.0 * d_mean);
  out.summary["bed"] = {{"file", out.bed_path},
                        {"grains", bed.grains.size()},
                        {"width_m", bed.walls.width_m()},
                        {"depth_m", bed.walls.floor_z_m - bed.surface_z_m},
                        {"mean_diameter_m", d_mean},
                        {"mass_model", to_string(bed.mass_model)},
                        {"thickness_m", bed.thickness_m},
                        {"gravity_mps2", bed.gravity_mps2},
                        {"packing_fraction", out.packing_fraction},
                        {"contacts", bed.contacts.pairs.size()},
                        {"wall_contacts", bed.contacts.walls.size()}};
  // dem bed writes no frames while settling; a positive output.frame_every_s asks for the settled bed's
  // frame, and 0 (the default) writes none, as in dem impact and dem intrude.
  if (frame_every(job.output) > 0.0) {
    FrameWriter fw = frame_writer(o.out_dir, job.output);
    fw.write(make_simulation(bed, law, rep.dt_s));
  }
  write_summary(job, out.summary, o);
  out.bed = made.bed;
  return out;
}

Bed prepare_impact_job(const ImpactJob& job, const ContactLaw& law, nlohmann::json& summary) {
  Bed bed = load_job_bed(job, summary);
  check_impact_preconditions(bed, law, job.impact);
  check_dem_work(impact_work(bed, law, job, job.gravity_mps2.value_or(bed.gravity_mps2)), job.output.limits);
  return bed;
}

ImpactJobRun run_impact_job(const ImpactJob& job, const ContactLaw& law, Bed bed, nlohmann::json summary,
                            const DemJobOptions& o) {
  FrameWriter fw;
  ImpactCallbacks cb;
  start_run(job, law, bed, summary, fw, cb, o, "impact");
  ImpactJobRun out;
  out.result = run_impact(bed, law, job.impact, cb);
  const ImpactResult& r = out.result;
  warn(o, r.dt_warning);
  write_trajectory_csv(o.out_dir + "/trajectory.csv", r);
  summary.update(impact_result_json(r, bed.grains.size()));
  summary["stats"]["frames"] = fw.written;
  write_summary(job, summary, o);
  out.frames = fw.written;
  out.summary = std::move(summary);
  // A run whose clock stopped advancing is a runtime failure, not an outcome (docs/errors.md).
  out.clock_failure = r.reason.rfind("clock", 0) == 0;
  return out;
}

Bed prepare_intrude_job(const IntrudeJob& job, const ContactLaw& law, nlohmann::json& summary) {
  Bed bed = load_job_bed(job, summary);
  check_dem_work(intrude_work(bed, law, job), job.output.limits);
  return bed;
}

IntrudeJobRun run_intrude_job(const IntrudeJob& job, const ContactLaw& law, Bed bed, nlohmann::json summary,
                              const DemJobOptions& o) {
  FrameWriter fw;
  IntrusionCallbacks cb;
  start_run(job, law, bed, summary, fw, cb, o, "intrude");
  IntrudeJobRun out;
  out.result = job.plate ? run_plate_intrusion(bed, law, job.plate_spec, cb) : run_disc_intrusion(bed, law, job.disc_spec, cb);
  const IntrusionResult& r = out.result;
  warn(o, r.dt_warning);
  out.length_m = job.plate ? job.plate_spec.length_m : 1.0;
  write_force_log_csv(o.out_dir + "/force_log.csv", r, out.length_m);
  summary.update(intrusion_summary_json(r, job.plate, out.length_m, bed.grains.size(), job.fit_depth_m, job.resolved));
  write_summary(job, summary, o);
  out.summary = std::move(summary);
  return out;
}

}  // namespace drft::dem
