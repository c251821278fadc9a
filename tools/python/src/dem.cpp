// The single DEM jobs (bed, impact, intrude): the config as `drft dem ...` reads it, run by the
// library's DEM jobs (drft/dem/dem_jobs.hpp) on a worker thread without the GIL (Ctrl-C stops it,
// cancel_watch.hpp); the result is the summary (JSON text) and the directory of the job's files.
#include "bindings.hpp"

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "cancel_watch.hpp"
#include "phase_progress.hpp"
#include "drft/dem/dem_jobs.hpp"

namespace drft::python {

namespace {

struct DemArgs {
  std::vector<std::string> sets, unsets;
  std::string out_dir;
  PhaseCallback progress;
};

// Runs `body(options)` with the job's options (cancel token, progress) under run_cancellable.
void run_job(const DemArgs& a, const std::function<void(const dem::DemJobOptions&)>& body) {
  PhaseProgress progress;
  run_cancellable(
      [&](const CancelToken* cancel) {
        dem::DemJobOptions o;
        o.out_dir = a.out_dir;
        o.cancel = cancel;
        o.progress = [&progress](const char* phase, double done, double total) { progress.update(phase, done, total); };
        body(o);
      },
      [&] { progress.report(a.progress); });
}

std::string bed(const ConfigDoc& doc, const DemArgs& a) {
  const dem::BedJob job = dem::read_bed_job(with_overrides(doc, a.sets, a.unsets), doc.dir);
  const dem::ContactLaw law = dem::make_contact_law(job.contact);
  dem::prepare_bed_job(job, law);
  std::string summary;
  run_job(a, [&](const dem::DemJobOptions& o) { summary = dem::run_bed_job_to_files(job, law, o).summary.dump(); });
  return summary;
}

// A clock that stopped advancing is a runtime failure, not an outcome (the CLI's exit status 3).
void check(const dem::ImpactJobRun& run) {
  if (run.clock_failure) throw Error("dem impact: " + run.result.reason);
}
void check(const dem::IntrudeJobRun&) {}

// A job on a bed file (impact, intrude): read, load and check the bed (GIL held), run (GIL released).
template <class Job, class Run>
std::string bed_job(const ConfigDoc& doc, const DemArgs& a, const char* command,
                    Job (*read)(const nlohmann::json&, const std::string&),
                    dem::Bed (*prepare)(const Job&, const dem::ContactLaw&, nlohmann::json&),
                    Run (*run)(const Job&, const dem::ContactLaw&, dem::Bed, nlohmann::json, const dem::DemJobOptions&)) {
  const Job job = read(with_overrides(doc, a.sets, a.unsets), doc.dir);
  const dem::ContactLaw law = dem::make_contact_law(job.contact);
  nlohmann::json summary = {{"command", command}};
  dem::Bed b = prepare(job, law, summary);
  std::string text;
  run_job(a, [&](const dem::DemJobOptions& o) {
    const Run done = run(job, law, std::move(b), std::move(summary), o);
    check(done);
    text = done.summary.dump();
  });
  return text;
}

std::string impact(const ConfigDoc& doc, const DemArgs& a) {
  return bed_job(doc, a, "dem impact", &dem::read_impact_job, &dem::prepare_impact_job, &dem::run_impact_job);
}

std::string intrude(const ConfigDoc& doc, const DemArgs& a) {
  return bed_job(doc, a, "dem intrude", &dem::read_intrude_job, &dem::prepare_intrude_job, &dem::run_intrude_job);
}

template <std::string (*Job)(const ConfigDoc&, const DemArgs&)>
void def_job(py::module_& m, const char* name, const char* doc) {
  m.def(
      name,
      [](const ConfigDoc& config, std::vector<std::string> sets, std::vector<std::string> unsets, std::string out_dir,
         PhaseCallback progress) {
        return Job(config, DemArgs{std::move(sets), std::move(unsets), std::move(out_dir), std::move(progress)});
      },
      py::arg("config"), py::arg("sets"), py::arg("unsets"), py::arg("out_dir"), py::arg("progress"), doc);
}

}  // namespace

void bind_dem(py::module_& m) {
  def_job<&bed>(m, "dem_bed", "`drft dem bed`: deposit (or import) and settle a bed into out_dir; summary.json's text.");
  def_job<&impact>(m, "dem_impact", "`drft dem impact`: launch into a bed; writes out_dir; summary.json's text.");
  def_job<&intrude>(m, "dem_intrude", "`drft dem intrude`: drive a plate or disc; writes out_dir; summary.json's text.");
}

}  // namespace drft::python
