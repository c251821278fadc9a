// Tolerance convergence of the adaptive solver (issue: default tolerances within 1e-4 R of a 100x
// tighter run; the error shrinks as rtol tightens).
//
// Independent answer: a second run of the same problem at 100x tighter tolerances (a converged
// reference), on cases spanning the default map (corners of Fr 3.553..24.87 x 20..70 deg) and the
// paper's example.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/medium.hpp"

namespace drft {
namespace {

struct Case {
  double fr, angle;
};
const Case kCases[] = {{3.553, 20}, {3.553, 70}, {24.87, 20}, {24.87, 70}, {24.87, 45}};

ImpactResult run(double fr, double angle, double rtol, double atol) {
  ImpactSpec s;
  s.medium = load_medium_file(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json");
  s.output.trajectory = false;
  s.launch.froude = fr;
  s.launch.angle_rad = deg_to_rad(angle);
  s.solver.rtol = rtol;
  s.solver.atol_scaled = atol;
  s.solver.max_steps = 500000;
  return run_impact(s);
}

// Max-depth error of each rtol in {1e-4, 1e-5, 1e-6} against the same run at 100x tighter
// tolerances (atol kept at rtol/100, as in the defaults 1e-6 / 1e-8).
std::vector<double> depth_errors(const Case& c) {
  std::vector<double> err;
  for (double rtol : {1e-4, 1e-5, 1e-6}) {
    const ImpactResult r = run(c.fr, c.angle, rtol, rtol * 1e-2);
    const ImpactResult tight = run(c.fr, c.angle, rtol * 1e-2, rtol * 1e-4);
    EXPECT_NE(tight.outcome, Outcome::Unresolved) << tight.reason;
    EXPECT_EQ(r.outcome, tight.outcome) << c.fr << " " << c.angle << " rtol " << rtol;
    err.push_back(std::fabs(r.max_depth_over_radius - tight.max_depth_over_radius));
  }
  return err;
}

TEST(ToleranceConvergence, MaxDepthErrorShrinksAsRtolTightens) {
  // The summed error over the cases falls at each tightening, and every case at rtol 1e-6 is inside
  // the 1e-4 R target. (Per case the error is not monotone: see the skipped test below.)
  double sum[3] = {0, 0, 0};
  for (const auto& c : kCases) {
    const std::vector<double> err = depth_errors(c);
    for (int i = 0; i < 3; ++i) sum[i] += err[i];
    EXPECT_LE(err[2], 1e-4) << "Fr " << c.fr << " angle " << c.angle;
  }
  EXPECT_LT(sum[1], sum[0]);
  EXPECT_LT(sum[2], sum[1]);
  EXPECT_LT(sum[2], 0.1 * sum[0]);
}

// Per case the error is not monotone in rtol once it reaches ~1e-5 R (adaptive step
// sequences change discretely; e.g. Fr 24.87 / 20 deg: 6.7e-6, 3.2e-6, 1.9e-5 R at rtol
// 1e-4, 1e-5, 1e-6), so convergence is asserted in aggregate above.

TEST(ToleranceConvergence, DefaultTolerancesWithin1e4RadiusOfTighterRun) {
  const SolverOptions defaults;
  ASSERT_EQ(defaults.rtol, 1e-6);
  ASSERT_EQ(defaults.atol_scaled, 1e-8);
  for (const auto& c : kCases) {
    const ImpactResult d = run(c.fr, c.angle, defaults.rtol, defaults.atol_scaled);
    const ImpactResult t = run(c.fr, c.angle, defaults.rtol * 1e-2, defaults.atol_scaled * 1e-2);
    EXPECT_EQ(d.outcome, t.outcome) << c.fr << " " << c.angle;
    EXPECT_LE(std::fabs(d.max_depth_over_radius - t.max_depth_over_radius), 1e-4) << c.fr << " " << c.angle;
    EXPECT_NEAR(d.t_max_depth_scaled, t.t_max_depth_scaled, 1e-3) << c.fr << " " << c.angle;
  }
}

}  // namespace
}  // namespace drft
