// The seed paper's own method, solver.method = "fixed_rk4" (20 segments, dt = 3.49e-4 scaled).
//
// Independent answer: the adaptive BDF solution of the same equations (a second method); at a
// fine fixed step with the exact arc the two must agree.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/solver/medium.hpp"

namespace drft {
namespace {

ImpactSpec base(double fr, double angle) {
  ImpactSpec s;
  s.medium = load_medium_file(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json");
  s.output.trajectory = false;
  s.launch.froude = fr;
  s.launch.angle_rad = deg_to_rad(angle);
  return s;
}

TEST(FixedRk4, PaperExampleWithItsDefaultsIsClassified) {
  // Through the config reader, so "fixed_rk4" picks its own defaults (polygon, 20 segments).
  nlohmann::json cfg = {{"medium", "generic_li2013"},
                        {"launch", {{"froude", 24.87}, {"angle_deg", 45}}},
                        {"solver", {{"method", "fixed_rk4"}}},
                        {"output", {{"trajectory", false}}}};
  const ImpactSpec spec = read_impact_config(cfg, std::string(DRFT_SOURCE_DIR) + "/data/configs");
  EXPECT_EQ(spec.solver.method, SolverMethod::FixedRk4);
  EXPECT_EQ(spec.solver.integration.mode, IntegrationMode::Polygon);
  EXPECT_EQ(spec.solver.integration.segments, 20);
  EXPECT_NEAR(spec.solver.dt_scaled, 3.49e-4, 1e-12);
  const ImpactResult r = run_impact(spec);
  EXPECT_NE(r.outcome, Outcome::Unresolved) << r.reason;
  EXPECT_TRUE(r.reason.empty());
  EXPECT_GT(r.max_depth_over_radius, 0.5);
  // Same outcome as the adaptive solver with the same polygon model.
  ImpactSpec bdf = spec;
  bdf.solver.method = SolverMethod::Bdf;
  const ImpactResult b = run_impact(bdf);
  EXPECT_EQ(r.outcome, b.outcome);
  EXPECT_NEAR(r.max_depth_over_radius, b.max_depth_over_radius, 1e-2);
  // Fixed steps: rhs evaluations are 4 per step.
  EXPECT_EQ(r.stats.rhs_evals, 4 * r.stats.steps);
}

TEST(FixedRk4, FineStepArcAgreesWithBdf) {
  struct Case {
    double fr, angle;
  };
  const Case cases[] = {{3.553, 20}, {3.553, 70}, {24.87, 20}, {24.87, 70}};
  for (const auto& c : cases) {
    ImpactSpec rk = base(c.fr, c.angle);
    rk.solver.method = SolverMethod::FixedRk4;
    rk.solver.integration.mode = IntegrationMode::Arc;
    rk.solver.dt_scaled = 3.49e-5;
    rk.solver.max_steps = 1000000;  // solver.max_steps caps fixed steps too; 10x finer steps need more
    const ImpactResult a = run_impact(rk);
    const ImpactResult b = run_impact(base(c.fr, c.angle));
    EXPECT_NE(a.outcome, Outcome::Unresolved) << a.reason;
    EXPECT_EQ(a.outcome, b.outcome) << c.fr << " " << c.angle;
    EXPECT_NEAR(a.max_depth_over_radius, b.max_depth_over_radius, 1e-3) << c.fr << " " << c.angle;
    EXPECT_NEAR(a.t_max_depth_scaled, b.t_max_depth_scaled, 1e-3) << c.fr << " " << c.angle;
  }
}

}  // namespace
}  // namespace drft

namespace drft {
namespace {

TEST(FixedRk4, OutputSamplingNeverChangesTheStepsOrStalls) {
  // Regression: a sample time within round-off of a step end used to make the fixed-step
  // loop return without stepping, forever. Sampling must not alter the step sequence either:
  // the same max depth and step count with output off, coarse and fine.
  ImpactSpec s = base(24.87, 70);
  s.solver.method = SolverMethod::FixedRk4;
  s.solver.integration.mode = IntegrationMode::Polygon;
  const ImpactResult off = run_impact(s);
  for (double every : {0.1, 0.001, 3.49e-4}) {
    s.output.trajectory = true;
    s.output.sample_every_scaled = every;
    const ImpactResult on = run_impact(s);
    EXPECT_EQ(on.stats.steps, off.stats.steps) << every;
    EXPECT_EQ(on.max_depth_over_radius, off.max_depth_over_radius) << every;
    EXPECT_LT(on.trajectory.size(), 2.0 * on.end_time_scaled / every + 1000) << every;
  }
}

}  // namespace
}  // namespace drft
