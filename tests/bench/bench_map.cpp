// Map builder benchmarks (docs/benchmarks.md, "Maps"):
//   BM_PaperMap        data/configs/paper_map.json (3 gravities x 55 x 65 = 10,725 impacts), full grid
//   BM_Adaptive257     257 x 257 at Earth: adaptive vs full agreement and the fraction of cells solved
//   BM_Adaptive1000    1000 x 1000 at Earth, adaptive (run alone for a meaningful peak RSS)
// Threads: DRFT_BENCH_THREADS (default: hardware concurrency). Files are not written here;
// `drft map` end-to-end wall times are measured with the CLI (see docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cstdlib>

#include "drft/common/config_reader.hpp"
#include "drft/campaign/map_builder.hpp"
#include "drft/solver/map_evaluator.hpp"
#include "drft/solver/map_spec.hpp"

namespace drft {
namespace {

std::size_t bench_threads() {
  const char* v = std::getenv("DRFT_BENCH_THREADS");
  return v != nullptr ? static_cast<std::size_t>(std::atoi(v)) : default_thread_count();
}

MapSpec paper_spec(long n_froude, long n_angle, bool earth_only) {
  const std::string dir = std::string(DRFT_SOURCE_DIR) + "/data/configs";
  Json root = load_json_file(dir + "/paper_map.json");
  if (n_froude > 0) root["map"]["froude"]["count"] = n_froude;
  if (n_angle > 0) root["map"]["angle_deg"]["count"] = n_angle;
  if (earth_only) root["gravity"] = Json::array({"earth"});
  return read_map_config(root, dir, true);
}

MapResult run(const MapSpec& spec, RefineMode mode, long coarse_step = 8) {
  const MapGrid grid = map_grid(spec);
  ThreadRunner runner(impact_evaluator_factory(spec), bench_threads());
  MapBuildOptions opt;
  opt.refine = {mode, coarse_step};
  return build_map(grid, opt, runner, {});
}

void rates(benchmark::State& state, const MapResult& r, std::size_t cells) {
  const double threads = static_cast<double>(bench_threads());
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["impacts"] = static_cast<double>(r.impacts());
  state.counters["wall_s"] = r.wall_seconds;
  state.counters["impacts_per_s"] = static_cast<double>(r.impacts()) / r.wall_seconds;
  state.counters["impacts_per_s_per_core"] = static_cast<double>(r.impacts()) / r.wall_seconds / threads;
  state.counters["cells_per_s_per_core"] = static_cast<double>(cells) / r.wall_seconds / threads;
  state.counters["mean_solve_ms"] = 1e3 * r.solve_seconds / static_cast<double>(r.impacts());
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void BM_PaperMap(benchmark::State& state) {
  const MapSpec spec = paper_spec(0, 0, false);
  for (auto _ : state) {
    const MapResult r = run(spec, RefineMode::Full);
    rates(state, r, r.codes.size());
  }
}
BENCHMARK(BM_PaperMap)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_PaperMapAdaptive(benchmark::State& state) {
  const MapSpec spec = paper_spec(0, 0, false);
  for (auto _ : state) {
    const MapResult r = run(spec, RefineMode::Adaptive, 4);
    rates(state, r, r.codes.size());
  }
}
BENCHMARK(BM_PaperMapAdaptive)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_Adaptive257(benchmark::State& state) {
  const MapSpec spec = paper_spec(257, 257, true);
  for (auto _ : state) {
    const MapResult full = run(spec, RefineMode::Full);
    const MapResult adaptive = run(spec, RefineMode::Adaptive, state.range(0));
    std::size_t same = 0;
    for (std::size_t k = 0; k < full.codes.size(); ++k) same += full.codes[k] == adaptive.codes[k] ? 1 : 0;
    rates(state, adaptive, adaptive.codes.size());
    state.counters["full_wall_s"] = full.wall_seconds;
    state.counters["full_impacts_per_s_per_core"] =
        static_cast<double>(full.impacts()) / full.wall_seconds / static_cast<double>(bench_threads());
    state.counters["agreement"] = static_cast<double>(same) / static_cast<double>(full.codes.size());
    state.counters["solved_fraction"] =
        static_cast<double>(adaptive.impacts()) / static_cast<double>(adaptive.codes.size());
  }
}
BENCHMARK(BM_Adaptive257)->Arg(8)->Arg(16)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_Adaptive1000(benchmark::State& state) {
  const MapSpec spec = paper_spec(1000, 1000, true);
  for (auto _ : state) {
    const MapResult r = run(spec, RefineMode::Adaptive, state.range(0));
    rates(state, r, r.codes.size());
    state.counters["solved_fraction"] = static_cast<double>(r.impacts()) / static_cast<double>(r.codes.size());
    state.counters["peak_rss_mb"] = peak_rss_mb();
  }
}
BENCHMARK(BM_Adaptive1000)->Arg(16)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace drft

BENCHMARK_MAIN();
