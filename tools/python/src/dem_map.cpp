// A DEM behaviour map: the config as `drft dem map` reads it, run by the library's DemMapJob (the
// same beds, evaluators, checkpoint and files as the CLI) on a thread pool without the GIL; Ctrl-C
// stops it within a second and leaves the checkpoint (resume=True continues it).
#include "bindings.hpp"

#include <optional>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "cancel_watch.hpp"
#include "dem_map_pictures.hpp"
#include "drft/dem/dem_map_job.hpp"
#include "phase_progress.hpp"

namespace drft::python {

namespace {

struct DemMapArgs {
  std::vector<std::string> sets, unsets;
  std::size_t threads = 0;
  std::string out_dir;
  bool resume = false, force = false, pictures = true;
  PhaseCallback progress;  // (phase, done, total): a bed's simulated seconds, then "cases" counted
};

// What Python gets back: the grid, every case's row and map.json.
struct DemMapRun {
  std::optional<MapGrid> grid;  // set when the job ran
  const MapGrid& cases() const { return *grid; }
  std::vector<MapRow> rows;
  std::vector<CellCode> cell_codes;
  std::vector<std::string> labels;
  std::vector<std::vector<double>> speeds_mps;  // per gravity, per Fr
  std::string summary;                          // map.json's text
  double wall_seconds = 0;
  std::uint64_t from_checkpoint = 0;
};

// The latest state for a Python callable: a bed's phase in simulated seconds, then the cases.
struct DemMapProgress {
  PhaseProgress latest;
  std::size_t done = 0, total = 0;  // cases (the writer's sinks are never called concurrently)
  void batch(std::size_t n) {
    total += n;
    latest.update("cases", static_cast<double>(done), static_cast<double>(total));
  }
  void advance() { latest.update("cases", static_cast<double>(++done), static_cast<double>(total)); }
};

std::unique_ptr<DemMapRun> solve_dem_map(const ConfigDoc& doc, const DemMapArgs& a) {
  dem::DemMapSpec spec = dem::read_dem_map_config(with_overrides(doc, a.sets, a.unsets), doc.dir, a.force);
  DemMapProgress progress;
  auto run = std::make_unique<DemMapRun>();
  const std::size_t threads = a.threads > 0 ? a.threads : default_thread_count();
  run_cancellable(
      [&](const CancelToken* cancel) {
        dem::DemMapJobOptions o;
        o.out_dir = a.out_dir;
        o.resume = a.resume;
        o.cancel = cancel;
        o.bed_progress = [&](const char* phase, double done, double total) { progress.latest.update(phase, done, total); };
        o.batch_started = [&](const std::string&, std::size_t n) { progress.batch(n); };
        o.case_finished = [&] { progress.advance(); };
        dem::DemMapJob job(std::move(spec), std::move(o));
        job.prepare_beds();
        ThreadRunner runner(job.evaluator_factory(), threads, cancel);
        const MapResult result = job.solve(runner);
        const nlohmann::json summary = job.finish_outputs(result, MapRunInfo{threads, 1, a.resume});
        if (a.pictures) cli::write_dem_map_pictures(a.out_dir, job.spec(), job.cases(), job.rows(), summary);
        job.remove_rank_checkpoints();
        run->grid = job.cases();
        run->rows = job.rows();
        std::vector<CellCode> case_codes(run->rows.size());
        for (std::size_t k = 0; k < case_codes.size(); ++k) case_codes[k] = cell_code(run->rows[k]);
        run->cell_codes = dem::combine_case_codes(run->cases(), case_codes);
        for (std::size_t g = 0; g < job.spec().gravities_mps2.size(); ++g) {
          run->labels.push_back(cli::dem_map_gravity_title(job.spec(), g));
        }
        for (const auto& g : summary.at("grid").at("speed_mps")) run->speeds_mps.push_back(g.get<std::vector<double>>());
        run->summary = summary.dump();
        run->wall_seconds = result.wall_seconds;
        run->from_checkpoint = result.from_checkpoint;
      },
      [&] { progress.latest.report(a.progress); });
  return run;
}

// A per-case value as a (gravity, angle, Fr, position) array.
template <class T, class Get>
py::array_t<T> per_case(const DemMapRun& r, Get get) {
  const MapGrid& g = r.cases();
  py::array_t<T> out({g.n_gravity(), g.n_angle(), g.n_froude(), g.repeats()});
  T* data = out.mutable_data();
  for (CellIndex k = 0; k < g.size(); ++k) {
    const MapCase c = g.at(k);
    data[((c.gravity_index * g.n_angle() + c.angle_index) * g.n_froude() + c.froude_index) * g.repeats() + c.repeat] =
        get(r.rows[k]);
  }
  return out;
}

py::array_t<std::uint8_t> cell_codes(const DemMapRun& r) {
  const MapGrid& g = r.cases();
  py::array_t<std::uint8_t> out({g.n_gravity(), g.n_angle(), g.n_froude()});
  for (std::size_t k = 0; k < r.cell_codes.size(); ++k) out.mutable_data()[k] = static_cast<std::uint8_t>(r.cell_codes[k]);
  return out;
}

}  // namespace

void bind_dem_map(py::module_& m) {
  py::class_<DemMapRun>(m, "DemMapRun", "One DEM map (use drft.dem.map, which wraps it in a DemMapResult).")
      .def("cell_codes", &cell_codes, "Cell codes (0 ricochet, 1 roll_out, 2 full_stop, 3 unresolved, 4 failed, "
                                      "5 mixed), uint8, shape (gravity, angle, Fr).")
      .def("case_codes", [](const DemMapRun& r) {
        return per_case<std::uint8_t>(r, [](const MapRow& row) { return static_cast<std::uint8_t>(cell_code(row)); });
      }, "Case codes, uint8, shape (gravity, angle, Fr, position).")
      .def("max_depth_over_radius", [](const DemMapRun& r) {
        return per_case<double>(r, [](const MapRow& row) { return row.max_depth_over_radius; });
      })
      .def("end_time_scaled", [](const DemMapRun& r) {
        return per_case<double>(r, [](const MapRow& row) { return row.end_time_scaled; });
      })
      .def("exit_froude", [](const DemMapRun& r) {
        return per_case<double>(r, [](const MapRow& row) { return row.exit_froude; });
      })
      .def("exit_angle_deg", [](const DemMapRun& r) {
        return per_case<double>(r, [](const MapRow& row) { return row.exit_angle_deg; });
      })
      .def_property_readonly("gravities_mps2", [](const DemMapRun& r) { return r.cases().gravities(); })
      .def_property_readonly("gravity_labels", [](const DemMapRun& r) { return r.labels; })
      .def_property_readonly("froude", [](const DemMapRun& r) { return r.cases().froude(); })
      .def_property_readonly("angle_deg", [](const DemMapRun& r) { return r.cases().angle_deg(); })
      .def_property_readonly("speed_mps", [](const DemMapRun& r) { return r.speeds_mps; })
      .def_property_readonly("summary_text", [](const DemMapRun& r) { return r.summary; })
      .def_property_readonly("wall_seconds", [](const DemMapRun& r) { return r.wall_seconds; })
      .def_property_readonly("from_checkpoint", [](const DemMapRun& r) { return r.from_checkpoint; });
  m.def(
      "dem_map",
      [](const ConfigDoc& doc, std::vector<std::string> sets, std::vector<std::string> unsets, std::size_t threads,
         std::string out_dir, bool resume, bool force, bool pictures, PhaseCallback progress) {
        return solve_dem_map(doc, DemMapArgs{std::move(sets), std::move(unsets), threads, std::move(out_dir), resume,
                                             force, pictures, std::move(progress)});
      },
      py::arg("config"), py::arg("sets"), py::arg("unsets"), py::arg("threads"), py::arg("out_dir"),
      py::arg("resume"), py::arg("force"), py::arg("pictures"), py::arg("progress"),
      "Read the config as `drft dem map` does and run the map (use drft.dem.map).");
}

}  // namespace drft::python
