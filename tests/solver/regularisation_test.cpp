// Effect of the near-rest regularisation (design §5.5; issue: "test its effect on outcomes and depths").
//
// Independent answers: (1) the model's answer must not depend on the smoothing speed v_reg once it is
// small (a converged parameter sweep 2.5e-3 / 5e-3 / 1e-2); (2) on ricochets, which never approach rest,
// the unregularised (sharp) model is the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/medium.hpp"

namespace drft {
namespace {

ImpactResult run(double fr, double angle, double v_reg, long max_steps = 50000) {
  ImpactSpec s;
  s.medium = load_medium_file(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json");
  s.output.trajectory = false;
  s.launch.froude = fr;
  s.launch.angle_rad = deg_to_rad(angle);
  s.solver.integration.v_reg = v_reg;
  s.solver.max_steps = max_steps;
  return run_impact(s);
}

TEST(Regularisation, SmoothingSpeedDoesNotChangeOutcomeOrDepth) {
  struct Case {
    double fr, angle;
  };
  const Case cases[] = {{3.553, 20}, {3.553, 70}, {24.87, 20}, {24.87, 70}, {24.87, 45}};
  for (const auto& c : cases) {
    const ImpactResult mid = run(c.fr, c.angle, 5e-3);
    ASSERT_NE(mid.outcome, Outcome::Unresolved) << mid.reason;
    for (double v_reg : {2.5e-3, 1e-2}) {
      const ImpactResult r = run(c.fr, c.angle, v_reg);
      EXPECT_EQ(r.outcome, mid.outcome) << "Fr " << c.fr << " angle " << c.angle << " v_reg " << v_reg;
      EXPECT_NEAR(r.max_depth_over_radius, mid.max_depth_over_radius, 5e-3 * mid.max_depth_over_radius)
          << "Fr " << c.fr << " angle " << c.angle << " v_reg " << v_reg;
    }
  }
}

TEST(Regularisation, SharpModelAgreesOnRicochets) {
  struct Case {
    double fr, angle;
  };
  const Case cases[] = {{24.87, 20}, {20.0, 22}, {15.0, 20}};
  int checked = 0;
  for (const auto& c : cases) {
    const ImpactResult reg = run(c.fr, c.angle, 5e-3);
    if (reg.outcome != Outcome::Ricochet) {
      continue;
    }
    ++checked;
    const ImpactResult sharp = run(c.fr, c.angle, 0.0, 2000000);
    EXPECT_EQ(sharp.outcome, Outcome::Ricochet) << c.fr << " " << c.angle << ": " << sharp.reason;
    EXPECT_NEAR(sharp.max_depth_over_radius, reg.max_depth_over_radius, 1e-3 * reg.max_depth_over_radius)
        << "Fr " << c.fr << " angle " << c.angle;
  }
  EXPECT_GE(checked, 2);
}

}  // namespace
}  // namespace drft
