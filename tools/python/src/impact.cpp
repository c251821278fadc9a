// One impact: the config as `drft run` reads it, solved without the GIL; the result keeps the
// spec so that the summary (summary.json) and the trajectory (trajectory.csv columns) are made
// only when asked for.
#include "bindings.hpp"

#include <cmath>
#include <ctime>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/solver/impact_output.hpp"

namespace drft::python {

namespace {

struct ImpactRun {
  ImpactSpec spec;
  ImpactResult result;
  double work_cpu_seconds = 0;  // thread CPU time of the C++ work: overrides, config, solve (benchmarks)
};

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

ImpactRun solve(const ConfigDoc& doc, const std::vector<std::string>& sets, const std::vector<std::string>& unsets) {
  py::gil_scoped_release release;
  const double t0 = thread_cpu_seconds();
  ImpactRun run;
  run.spec = sets.empty() && unsets.empty() ? read_impact_config(doc.root, doc.dir)
                                            : read_impact_config(with_overrides(doc, sets, unsets), doc.dir);
  run.result = run_impact(run.spec);
  run.work_cpu_seconds = thread_cpu_seconds() - t0;
  return run;
}

// The columns of trajectory.csv (kTrajectoryHeader), as full-precision arrays.
py::dict trajectory_arrays(const ImpactRun& run) {
  static const char* kNames[] = {"t_s", "x_m", "z_m", "phi_rad", "vx_mps", "vz_mps",
                                 "omega_radps", "t_scaled", "x_over_radius", "z_over_radius", "froude"};
  constexpr int kColumns = 11;
  const auto n = static_cast<py::ssize_t>(run.result.trajectory.size());
  std::vector<py::array_t<double>> columns;
  std::vector<double*> data;
  for (int c = 0; c < kColumns; ++c) {
    columns.emplace_back(n);
    data.push_back(columns.back().mutable_data());
  }
  const double g = run.spec.gravity_mps2, R = run.spec.projectile.radius_m;
  for (py::ssize_t i = 0; i < n; ++i) {
    const TrajectorySample& p = run.result.trajectory[static_cast<std::size_t>(i)];
    const SiState si = to_si(p.t_scaled, p.state, g, R);
    const double row[kColumns] = {si.t_s,        si.x_m,     si.z_m,     si.phi_rad,
                                  si.vx_mps,     si.vz_mps,  si.omega_radps, p.t_scaled,
                                  p.state.x,     p.state.z,  std::hypot(p.state.vx, p.state.vz)};
    for (int c = 0; c < kColumns; ++c) data[c][i] = row[c];
  }
  py::dict out;
  for (int c = 0; c < kColumns; ++c) out[kNames[c]] = columns[c];
  return out;
}

}  // namespace

void bind_impact(py::module_& m) {
  py::class_<ImpactRun>(m, "ImpactRun", "One solved impact (use drft.run, which wraps it in a Result).")
      .def_property_readonly("outcome", [](const ImpactRun& r) { return to_string(r.result.outcome); })
      .def_property_readonly("reason", [](const ImpactRun& r) { return r.result.reason; })
      .def_property_readonly("max_depth_over_radius", [](const ImpactRun& r) { return r.result.max_depth_over_radius; })
      .def_property_readonly("end_time_scaled", [](const ImpactRun& r) { return r.result.end_time_scaled; })
      .def_property_readonly("run_failure", [](const ImpactRun& r) { return is_run_failure(r.result); })
      .def_property_readonly("trajectory_rows", [](const ImpactRun& r) { return r.result.trajectory.size(); })
      .def_readonly("work_cpu_seconds", &ImpactRun::work_cpu_seconds,
                    "Thread CPU time of the call's C++ work (config, solve) [s]: the reference of the overhead benchmark.")
      .def("summary_text", [](const ImpactRun& r) { return impact_summary(r.spec, r.result).dump(); },
           "summary.json's content (JSON text).")
      .def("trajectory", &trajectory_arrays, "trajectory.csv's columns as numpy arrays.");
  m.def("run_impact", &solve, py::arg("config"), py::arg("sets") = std::vector<std::string>{},
        py::arg("unsets") = std::vector<std::string>{},
        "Read the config as `drft run` does (overrides as --set KEY=VALUE / --unset KEY) and solve the impact.");
}

}  // namespace drft::python
