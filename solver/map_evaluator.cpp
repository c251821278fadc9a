#include "drft/solver/map_evaluator.hpp"

#include <chrono>
#include <memory>
#include <set>
#include <thread>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft {
namespace {

// Solvers for one worker, built on first use for each gravity.
struct WorkerSolvers {
  ImpactSpec setup;
  std::vector<std::unique_ptr<ImpactSolver>> by_gravity;

  ImpactSolver& get(std::size_t g, double gravity_mps2) {
    if (by_gravity[g] == nullptr) {
      ImpactSpec s = setup;
      s.gravity_mps2 = gravity_mps2;
      by_gravity[g] = std::make_unique<ImpactSolver>(s);
    }
    return *by_gravity[g];
  }
};

}  // namespace

EvaluatorFactory impact_evaluator_factory(const MapSpec& spec) {
  ImpactSpec setup = spec.base;
  setup.output.trajectory = false;
  const std::size_t n_gravity = spec.gravities_mps2.size();
  return [setup, n_gravity]() -> CaseEvaluator {
    auto solvers = std::make_shared<WorkerSolvers>();
    solvers->setup = setup;
    solvers->by_gravity.resize(n_gravity);
    return [solvers](const MapCase& c) {
      LaunchSpec launch;
      launch.froude = c.froude;
      launch.angle_rad = deg_to_rad(c.angle_deg);
      return row_from_result(solvers->get(c.gravity_index, c.gravity_mps2).solve(launch));
    };
  };
}

EvaluatorFactory with_debug_hooks(EvaluatorFactory inner, const MapDebugOptions& debug) {
  if (debug.fail_cells.empty() && debug.delay_ms <= 0) return inner;
  const std::set<std::array<long, 3>> fail(debug.fail_cells.begin(), debug.fail_cells.end());
  const double delay_ms = debug.delay_ms;
  return [inner, fail, delay_ms]() -> CaseEvaluator {
    CaseEvaluator eval = inner();
    return [eval, fail, delay_ms](const MapCase& c) {
      if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(delay_ms));
      const std::array<long, 3> key{static_cast<long>(c.gravity_index), static_cast<long>(c.angle_index),
                                    static_cast<long>(c.froude_index)};
      if (fail.count(key) != 0) throw SolverError("injected failure (map.debug.fail_cells)");
      return eval(c);
    };
  };
}

}  // namespace drft
