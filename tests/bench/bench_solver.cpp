// Solver benchmarks (Google Benchmark; not run by ctest). Results: docs/benchmarks.md.
//
//   build/bench/bench_solver --benchmark_filter=Case      per-impact cost on the benchmark cases
//   build/bench/bench_solver --benchmark_filter=Grid      the default 55 x 65 grid, adaptive and fixed_rk4
//   build/bench/bench_solver --benchmark_filter=Accuracy  fixed_rk4 refined (segments, dt) vs adaptive error
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "paper_example_spec.hpp"
#include "thread_cpu.hpp"

namespace {
using namespace drft;

using bench::thread_cpu_seconds;

ImpactSpec base_spec() { return bench::paper_example_spec(); }

// Corners, edges and the paper's example (Fr, angle in degrees).
const std::vector<std::pair<double, double>> kCases = {
    {3.553, 20}, {3.553, 70}, {24.87, 20}, {24.87, 70}, {5, 20}, {5, 70}, {10, 45}, {15, 30}, {24.87, 45}};

LaunchSpec launch(const ImpactSpec& s, double fr, double angle_deg) {
  LaunchSpec l = s.launch;
  l.froude = fr;
  l.angle_rad = deg_to_rad(angle_deg);
  return l;
}

ImpactSpec with_method(ImpactSpec s, SolverMethod m, IntegrationMode mode, int segments, double dt) {
  s.solver.method = m;
  s.solver.integration.mode = mode;
  s.solver.integration.segments = segments;
  s.solver.dt_scaled = dt;
  return s;
}

void BM_Case(benchmark::State& state) {
  const auto& c = kCases[static_cast<std::size_t>(state.range(0))];
  ImpactSpec spec = base_spec();
  if (state.range(1) == 1) spec = with_method(spec, SolverMethod::FixedRk4, IntegrationMode::Polygon, 20, 3.49e-4);
  ImpactSolver solver(spec);
  long rhs = 0;
  for (auto _ : state) {
    const ImpactResult r = solver.solve(launch(spec, c.first, c.second));
    rhs = r.stats.rhs_evals;
    benchmark::DoNotOptimize(r.max_depth_over_radius);
  }
  state.counters["rhs"] = static_cast<double>(rhs);
  state.SetLabel((state.range(1) == 1 ? "fixed_rk4 Fr " : "bdf Fr ") + std::to_string(c.first) + " " +
                 std::to_string(static_cast<int>(c.second)) + " deg");
}
BENCHMARK(BM_Case)->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7, 8}, {0, 1}})->Unit(benchmark::kMicrosecond);

// The default grid (D14): 55 angles x 65 Fr on [20, 70] x [3.553, 24.87].
void run_grid(benchmark::State& state, const ImpactSpec& spec) {
  ImpactSolver solver(spec);
  std::vector<double> wall, rhs;
  int unresolved = 0;
  for (auto _ : state) {
    wall.clear();
    rhs.clear();
    unresolved = 0;
    for (int a = 0; a < 55; ++a) {
      for (int f = 0; f < 65; ++f) {
        const double t0 = thread_cpu_seconds();
        const ImpactResult r = solver.solve(launch(spec, 3.553 + f * (24.87 - 3.553) / 64, 20 + 50.0 * a / 54));
        wall.push_back(thread_cpu_seconds() - t0);
        rhs.push_back(static_cast<double>(r.stats.rhs_evals));
        unresolved += r.outcome == Outcome::Unresolved;
      }
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  double total = 0;
  for (double w : wall) total += w;
  state.counters["median_rhs"] = median(rhs);
  state.counters["max_rhs"] = *std::max_element(rhs.begin(), rhs.end());
  state.counters["median_cpu_ms"] = median(wall) * 1e3;
  state.counters["max_cpu_ms"] = *std::max_element(wall.begin(), wall.end()) * 1e3;
  state.counters["total_cpu_s"] = total;
  state.counters["unresolved"] = unresolved;
}

void BM_GridAdaptive(benchmark::State& state) { run_grid(state, base_spec()); }
BENCHMARK(BM_GridAdaptive)->Iterations(1)->Unit(benchmark::kSecond);

void BM_GridFixedRk4(benchmark::State& state) {
  run_grid(state, with_method(base_spec(), SolverMethod::FixedRk4, IntegrationMode::Polygon, 20, 3.49e-4));
}
BENCHMARK(BM_GridFixedRk4)->Iterations(1)->Unit(benchmark::kSecond);

// Max-depth error over the benchmark cases against a tight arc-mode BDF reference.
void accuracy(benchmark::State& state, const ImpactSpec& spec) {
  ImpactSpec ref = base_spec();
  ref.solver.rtol = 1e-10;
  ref.solver.atol_scaled = 1e-12;
  ImpactSolver ref_solver(ref), solver(spec);
  std::vector<double> ref_depth;
  for (const auto& c : kCases) ref_depth.push_back(ref_solver.solve(launch(ref, c.first, c.second)).max_depth_over_radius);
  double err = 0, seconds = 0, rhs = 0;
  for (auto _ : state) {
    err = seconds = rhs = 0;
    for (std::size_t i = 0; i < kCases.size(); ++i) {
      const double t0 = thread_cpu_seconds();
      const ImpactResult r = solver.solve(launch(spec, kCases[i].first, kCases[i].second));
      seconds += thread_cpu_seconds() - t0;
      rhs += static_cast<double>(r.stats.rhs_evals);
      err = std::max(err, std::fabs(r.max_depth_over_radius - ref_depth[i]));
    }
  }
  state.counters["max_depth_err_R"] = err;
  state.counters["cpu_s_all_cases"] = seconds;
  state.counters["rhs_all_cases"] = rhs;
}

void BM_AccuracyAdaptive(benchmark::State& state) { accuracy(state, base_spec()); }
BENCHMARK(BM_AccuracyAdaptive)->Iterations(1)->Unit(benchmark::kMillisecond);

// Args: polygon segments, dt_scaled * 1e6.
void BM_AccuracyFixedRk4(benchmark::State& state) {
  accuracy(state, with_method(base_spec(), SolverMethod::FixedRk4, IntegrationMode::Polygon,
                              static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) * 1e-6));
}
BENCHMARK(BM_AccuracyFixedRk4)
    ->ArgsProduct({{20, 80, 320}, {349, 110, 35}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// The same with the exact-arc force (isolates the time-stepping error).
void BM_AccuracyFixedRk4Arc(benchmark::State& state) {
  accuracy(state, with_method(base_spec(), SolverMethod::FixedRk4, IntegrationMode::Arc, 20,
                              static_cast<double>(state.range(0)) * 1e-6));
}
BENCHMARK(BM_AccuracyFixedRk4Arc)->Arg(349)->Arg(110)->Arg(35)->Arg(11)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
