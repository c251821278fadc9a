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

// Solvers for one worker, built on first use for each gravity (and one that records paths).
struct WorkerSolvers {
  ImpactSpec setup;
  std::vector<std::unique_ptr<ImpactSolver>> by_gravity;
  std::unique_ptr<ImpactSolver> tracing;

  ImpactSolver& get_tracing(double gravity_mps2) {
    if (tracing == nullptr) {
      ImpactSpec s = setup;
      s.gravity_mps2 = gravity_mps2;
      s.output.trajectory = true;
      s.output.sample_every_scaled = kPathSampleScaled;
      s.output.sample_between_steps = true;  // the same steps and events as the untraced solvers
      tracing = std::make_unique<ImpactSolver>(s);
    }
    return *tracing;
  }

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

CasePath reduced_path(const ImpactResult& r, std::size_t max_points) {
  CasePath full;
  full.t.reserve(r.trajectory.size());
  for (const TrajectorySample& q : r.trajectory) {
    full.t.push_back(q.t_scaled);
    full.x.push_back(q.state.x);
    full.z.push_back(q.state.z);
  }
  full.t_max_depth = r.t_max_depth_scaled;
  full.x_max_depth = r.x_at_max_depth;
  full.max_depth = r.max_depth_over_radius;
  return reduce_path(full, max_points);
}

EvaluatorFactory impact_evaluator_factory(const MapSpec& spec, PathStore* paths, PathPlan plan) {
  ImpactSpec setup = spec.base;
  setup.output.trajectory = false;
  const std::size_t n_gravity = spec.gravities_mps2.size();
  return [setup, n_gravity, paths, plan]() -> CaseEvaluator {
    auto solvers = std::make_shared<WorkerSolvers>();
    solvers->setup = setup;
    solvers->by_gravity.resize(n_gravity);
    return [solvers, paths, plan](const MapCase& c) {
      LaunchSpec launch;
      launch.froude = c.froude;
      launch.angle_rad = deg_to_rad(c.angle_deg);
      if (paths != nullptr && c.gravity_index == 0 && plan.sampled(c.angle_index, c.froude_index)) {
        const ImpactResult r = solvers->get_tracing(c.gravity_mps2).solve(launch);
        paths->put(c, reduced_path(r, plan.max_points));
        return row_from_result(r);
      }
      return row_from_result(solvers->get(c.gravity_index, c.gravity_mps2).solve(launch));
    };
  };
}

}  // namespace drft
