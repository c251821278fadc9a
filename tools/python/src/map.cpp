// A behaviour map: the config as `drft map` reads it, solved by the library's MapJob (the same
// evaluators, builder and files as the CLI) on a thread pool without the GIL; Ctrl-C stops it
// (cancel_watch.hpp) and, with an output directory, leaves the checkpoint for resume=True.
#include "bindings.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "cancel_watch.hpp"
#include "drft/solver/map_job.hpp"
#include "drft/solver/map_output.hpp"

namespace drft::python {

namespace {

struct MapRun {
  MapSpec spec;
  MapGrid grid;
  MapResult result;
  MapStats stats;
  MapRunInfo info;
  std::vector<double> depth, end_time;  // max depth / R and end time / sqrt(R/g) per cell, grid order
};

struct MapArgs {
  std::vector<std::string> sets, unsets;
  std::size_t threads = 0;
  std::string out_dir;
  bool resume = false, force = false;
  std::function<void(std::size_t, std::size_t)> progress;  // (cases finished, cases to solve)
};

// The progress of a running map, read by the watching thread.
struct MapProgress {
  std::atomic<std::size_t> done{0}, total{0};
  void start(std::size_t n) { total += n; }
  void advance() { ++done; }
};

std::unique_ptr<MapRun> solve_map(const ConfigDoc& doc, const MapArgs& a) {
  const MapSpec spec = read_map_config(with_overrides(doc, a.sets, a.unsets), doc.dir, a.force);
  MapProgress progress;
  MapJobOptions options;
  options.out_dir = a.out_dir;
  options.resume = a.resume;
  options.batch_started = [&progress](const std::string&, std::size_t n) { progress.start(n); };
  options.case_finished = [&progress] { progress.advance(); };
  MapRun* target = nullptr;  // set once the job (and so the grid) exists, before any row
  options.row_seen = [&target](const MapCase& c, const MapRow& row) {
    target->depth[c.cell] = row.max_depth_over_radius;
    target->end_time[c.cell] = row.end_time_scaled;
  };
  MapJob job(spec, options);
  auto run = std::make_unique<MapRun>(MapRun{spec, job.grid(), {}, {}, {}, {}, {}});
  target = run.get();
  run->depth.assign(run->grid.size(), std::numeric_limits<double>::quiet_NaN());
  run->end_time = run->depth;
  run->info = MapRunInfo{a.threads > 0 ? a.threads : default_thread_count(), 1, a.resume};
  const EvaluatorFactory factory = job.evaluator_factory();
  run_cancellable(
      [&](const CancelToken* cancel) {
        ThreadRunner runner(factory, run->info.threads, cancel);
        run->result = job.solve(runner);
      },
      [&] {
        if (a.progress) a.progress(progress.done.load(), progress.total.load());
      });
  run->stats = job.finish_outputs(run->result, run->info);
  job.remove_checkpoint();
  return run;
}

// A grid-order vector as a (gravity, angle, Fr) array.
template <class T>
py::array_t<T> cube(const MapGrid& grid, const std::vector<T>& values) {
  py::array_t<T> out({grid.n_gravity(), grid.n_angle(), grid.n_froude()});
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<std::uint8_t> codes(const MapRun& r) {
  std::vector<std::uint8_t> v(r.result.codes.size());
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<std::uint8_t>(r.result.codes[k]);
  return cube(r.grid, v);
}

std::vector<std::string> labels(const MapRun& r) {
  std::vector<std::string> out;
  for (std::size_t g = 0; g < r.spec.gravities_mps2.size(); ++g) {
    out.push_back(r.spec.gravity_labels[g].empty() ? std::to_string(r.spec.gravities_mps2[g]) : r.spec.gravity_labels[g]);
  }
  return out;
}

}  // namespace

void bind_map(py::module_& m) {
  py::class_<MapRun>(m, "MapRun", "One solved map (use drft.map, which wraps it in a MapResult).")
      .def("codes", &codes, "Cell outcome codes (0 ricochet, 1 roll_out, 2 full_stop, 3 unresolved, 4 failed), "
                            "uint8, shape (gravity, angle, Fr).")
      .def("max_depth_over_radius", [](const MapRun& r) { return cube(r.grid, r.depth); })
      .def("end_time_scaled", [](const MapRun& r) { return cube(r.grid, r.end_time); })
      .def_property_readonly("gravities_mps2", [](const MapRun& r) { return r.grid.gravities(); })
      .def_property_readonly("gravity_labels", &labels)
      .def_property_readonly("froude", [](const MapRun& r) { return r.grid.froude(); })
      .def_property_readonly("angle_deg", [](const MapRun& r) { return r.grid.angle_deg(); })
      .def_property_readonly("axis_keys", [](const MapRun& r) {
        std::vector<std::string> keys;
        for (const auto& g : r.spec.generic) keys.push_back(g.key);
        return keys;  // empty: a Fr x angle map
      })
      .def_property_readonly("agreement", [](const MapRun& r) { return r.stats.agreement_all; })
      .def("fractions", [](const MapRun& r) {
        std::vector<std::vector<double>> f;
        for (const auto& g : r.stats.gravities) f.emplace_back(g.fractions.begin(), g.fractions.end());
        return f;
      }, "Area fraction of each code per gravity: [gravity][code].")
      .def("stats_text", [](const MapRun& r) { return map_stats_to_json(r.stats, labels(r)).dump(); })
      .def("summary_text", [](const MapRun& r) {
        return map_summary_json(r.spec, r.grid, r.result, r.stats, r.info).dump();
      }, "map.json's content (JSON text).")
      .def_property_readonly("wall_seconds", [](const MapRun& r) { return r.result.wall_seconds; })
      .def_property_readonly("impacts", [](const MapRun& r) { return r.result.impacts(); })
      .def_property_readonly("from_checkpoint", [](const MapRun& r) { return r.result.from_checkpoint; });
  m.def(
      "run_map",
      [](const ConfigDoc& doc, std::vector<std::string> sets, std::vector<std::string> unsets, std::size_t threads,
         std::string out_dir, bool resume, bool force, std::function<void(std::size_t, std::size_t)> progress) {
        return solve_map(doc, MapArgs{std::move(sets), std::move(unsets), threads, std::move(out_dir), resume, force,
                                      std::move(progress)});
      },
      py::arg("config"), py::arg("sets"), py::arg("unsets"), py::arg("threads"), py::arg("out_dir"),
      py::arg("resume"), py::arg("force"), py::arg("progress"),
      "Read the config as `drft map` does and solve the map (use drft.map).");
}

}  // namespace drft::python
