#include "drft/solver/map_evaluator.hpp"

#include <cmath>
#include <memory>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft {

MapRow row_from_result(const ImpactResult& r) {
  MapRow row;
  row.outcome = r.outcome;
  row.max_depth_over_radius = r.max_depth_over_radius;
  row.end_time_scaled = r.end_time_scaled;
  row.steps = r.stats.steps;
  row.wall_seconds = r.stats.wall_seconds;
  row.final_depth_over_radius = r.final_state.depth();
  row.travel_over_radius = r.final_state.x - r.x_at_max_depth;
  if (r.outcome == Outcome::Ricochet) {  // the final state is the one at the surface exit
    row.exit_froude = std::hypot(r.final_state.vx, r.final_state.vz);
    row.exit_angle_deg = rad_to_deg(std::atan2(-r.final_state.vz, r.final_state.vx));
  }
  if (r.outcome != Outcome::Unresolved) {
    row.status = RowStatus::Ok;
  } else {
    row.status = is_run_failure(r) ? RowStatus::Failed : RowStatus::Unresolved;
    row.reason = r.reason;
  }
  return row;
}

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

}  // namespace drft
