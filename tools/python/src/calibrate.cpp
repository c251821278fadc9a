// A calibration: the config as `drft calibrate` reads it, run by the library's calibration job on
// a worker thread without the GIL (Ctrl-C stops it; resume=True reuses the finished runs), with
// the same pictures as the CLI (tools/calibrate_plots.hpp).
#include "bindings.hpp"

#include <atomic>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "calibrate_plots.hpp"
#include "cancel_watch.hpp"
#include "drft/calibration/job.hpp"

namespace drft::python {

namespace {

struct CalibrateArgs {
  std::vector<std::string> sets, unsets;
  std::string work_dir, medium_path;
  int threads = 0;
  bool resume = false;
  std::function<void(double, double)> progress;  // (finished weight, total weight) of the plate runs
};

// (medium path, work dir) of the finished calibration.
std::pair<std::string, std::string> calibrate(const ConfigDoc& doc, const CalibrateArgs& a) {
  using namespace drft::calibration;
  const CalibrationSpec spec = read_calibration_spec(with_overrides(doc, a.sets, a.unsets), doc.dir);
  JobOptions job;
  job.work_dir = a.work_dir.empty() ? default_work_dir(spec) : a.work_dir;
  job.medium_path = a.medium_path;
  job.threads = a.threads;
  job.resume = a.resume;
  std::atomic<double> done{0}, total{0};
  job.run_done = [&](const RunResult&, double d, double t) {
    done = d;
    total = t;
  };
  JobResult result;
  run_cancellable(
      [&](const CancelToken* cancel) {
        job.cancel = cancel;
        result = run_calibration_job(spec, job);
        plot_force_depth(result.calibration, spec, job.work_dir + "/force_depth.png");
        plot_alpha_fit(result.calibration, spec, job.work_dir + "/alpha_fit.png");
      },
      [&] {
        if (a.progress && total.load() > 0) a.progress(done.load(), total.load());
      });
  return {result.medium_path, job.work_dir};
}

}  // namespace

void bind_calibrate(py::module_& m) {
  m.def(
      "calibrate",
      [](const ConfigDoc& config, std::vector<std::string> sets, std::vector<std::string> unsets, std::string work_dir,
         std::string medium_path, int threads, bool resume, std::function<void(double, double)> progress) {
        return calibrate(config, CalibrateArgs{std::move(sets), std::move(unsets), std::move(work_dir),
                                               std::move(medium_path), threads, resume, std::move(progress)});
      },
      py::arg("config"), py::arg("sets"), py::arg("unsets"), py::arg("work_dir"), py::arg("medium_path"),
      py::arg("threads"), py::arg("resume"), py::arg("progress"),
      "`drft calibrate`: plate runs -> medium file; returns (medium path, work dir).");
}

}  // namespace drft::python
