#include "drft/dem/bed_job.hpp"

#include "drft/dem/bed_io.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {

namespace {

ProgressFn phase(const PhaseProgressFn& progress, const char* name) {
  if (!progress) return nullptr;
  return [progress, name](double done, double total) { progress(name, done, total); };
}

}  // namespace

BedJobResult run_bed_job(const BedJob& job, const ContactLaw& law, const PhaseProgressFn& progress) {
  BedJobResult out;
  if (job.import_path.empty()) {
    out.bed = build_bed(job.deposit, law, &out.settle, phase(progress, "settle"));
  } else {
    out.bed = import_bed(job.import_path, job.import_options);
    const TimeStepChoice ts = choose_time_step(law, out.bed.grains, 0.1, job.deposit.dt_s, job.deposit.steps_per_contact);
    enforce_time_step(ts, job.deposit.allow_coarse_dt);
    out.settle = settle_bed(out.bed, law, job.deposit.settle, ts.dt_s, phase(progress, "settle"));
    normalise_surface(out.bed);
  }
  if (job.regravitate) {
    out.regravitate = regravitate_bed(out.bed, law, job.regravitate->gravity_mps2, job.regravitate->settle,
                                      out.settle.dt_s, phase(progress, "relax"));
  }
  out.bed.info["contact"] = to_json(job.contact);
  return out;
}

nlohmann::json settle_json(const SettleReport& r) {
  return {{"time_s", r.time_s},
          {"steps", r.steps},
          {"dt_s", r.dt_s},
          {"converged", r.converged},
          {"ke_per_grain_over_mgd", r.ke_per_grain_over_mgd},
          {"max_overlap_over_diameter", r.max_overlap_over_diameter}};
}

}  // namespace drft::dem
