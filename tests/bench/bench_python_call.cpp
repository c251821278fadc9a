// The C++ side of one drft.run call (Google Benchmark; not run by ctest), the reference for the
// Python per-call overhead (tests/bench/python_overhead.py, docs/benchmarks.md "Python module"):
//
//   build/bench/bench_python_call
//
// BM_RunFromConfig: what drft.run(Config) does in C++ for a trajectory-off impact: read the
//   parsed config (medium file included) and solve. BM_SolveOnly: the solve of a read spec.
// Times are thread CPU times per call.
#include <ctime>
#include <string>

#include <benchmark/benchmark.h>

#include "drft/common/config_reader.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "thread_cpu.hpp"

namespace {
using namespace drft;

using bench::thread_cpu_seconds;

const std::string kDir = std::string(DRFT_SOURCE_DIR) + "/data/configs";

Json trajectory_off_config() {
  Json j = load_json_file(kDir + "/paper_example.json");
  j["output"]["trajectory"] = false;
  return j;
}

void BM_RunFromConfig(benchmark::State& state) {
  const Json j = trajectory_off_config();
  for (auto _ : state) {
    const double t0 = thread_cpu_seconds();
    const ImpactSpec spec = read_impact_config(j, kDir);
    benchmark::DoNotOptimize(run_impact(spec).max_depth_over_radius);
    state.SetIterationTime(thread_cpu_seconds() - t0);
  }
}
BENCHMARK(BM_RunFromConfig)->UseManualTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);

void BM_SolveOnly(benchmark::State& state) {
  const ImpactSpec spec = read_impact_config(trajectory_off_config(), kDir);
  for (auto _ : state) {
    const double t0 = thread_cpu_seconds();
    benchmark::DoNotOptimize(run_impact(spec).max_depth_over_radius);
    state.SetIterationTime(thread_cpu_seconds() - t0);
  }
}
BENCHMARK(BM_SolveOnly)->UseManualTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
