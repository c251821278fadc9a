// Bounds on derived work and loops that must advance (docs/errors.md, "Bounds on derived work"):
// the trajectory-row bound of drft run, the fixed_rk4 clock bound, the sampling and contact loops
// that report `unresolved` instead of a classification, and the fixed RK4 stepper's RHS checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "../../solver/contact_stepper.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/solver/medium.hpp"

namespace drft {
namespace {

const std::string kConfigs = std::string(DRFT_SOURCE_DIR) + "/data/configs";

nlohmann::json paper_example() {
  return {{"medium", "generic_li2013"}, {"launch", {{"froude", 24.87}, {"angle_deg", 45}}}};
}

std::string config_error(const nlohmann::json& cfg) {
  try {
    (void)read_impact_config(cfg, kConfigs);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RunBounds, SampleSpacingOfOneNanoTimeIsRefusedWithTheCount) {
  nlohmann::json cfg = paper_example();
  cfg["output"] = {{"sample_every_scaled", 1e-9}};
  EXPECT_EQ(config_error(cfg),
            "output.sample_every_scaled = 1e-09: 1e+11 trajectory rows over t_max_scaled 100; at most 1e+07 (raise "
            "output.max_rows or sample less often)");
}

TEST(RunBounds, SampleSpacingBelowTheResolutionOfTimeIsRefused) {
  nlohmann::json cfg = paper_example();
  cfg["output"] = {{"sample_every_scaled", 1e-300}};
  EXPECT_NE(config_error(cfg).find("output.sample_every_scaled = 1e-300: 1e+302 trajectory rows"), std::string::npos);
}

TEST(RunBounds, MaxRowsLiftsTheBoundAndNoTrajectoryNeedsNone) {
  nlohmann::json cfg = paper_example();
  cfg["output"] = {{"sample_every_scaled", 1e-5}};
  EXPECT_NE(config_error(cfg), "");  // 1e7 + 1 rows
  cfg["output"]["max_rows"] = 20000000;
  EXPECT_EQ(config_error(cfg), "");
  cfg["output"] = {{"sample_every_scaled", 1e-300}, {"trajectory", false}};
  EXPECT_EQ(config_error(cfg), "");
}

TEST(RunBounds, FixedStepBelowTheClockResolutionIsRefused) {
  nlohmann::json cfg = paper_example();
  cfg["solver"] = {{"method", "fixed_rk4"}, {"dt_scaled", 1e-300}};
  EXPECT_NE(config_error(cfg).find("solver.dt_scaled = 1e-300: 1e+302 fixed steps over t_max_scaled 100"),
            std::string::npos);
  cfg["solver"]["method"] = "bdf";  // an adaptive method does not take dt_scaled steps
  EXPECT_EQ(config_error(cfg), "");
}

ImpactSpec base_spec() { return read_impact_config(paper_example(), kConfigs); }

TEST(LoopProgress, SamplingThatCannotKeepUpIsUnresolvedNotARicochet) {
  // Past the config reader (library use): the run must stop with a reason, not classify (with a
  // spacing of 1e-300 CVODE reported a surface exit at t = 1e-300: a "ricochet" of depth 0).
  ImpactSpec spec = base_spec();
  spec.output.sample_every_scaled = 1e-300;
  const ImpactResult r = run_impact(spec);
  EXPECT_EQ(r.outcome, Outcome::Unresolved);
  EXPECT_EQ(r.reason.rfind("sampling", 0), 0u) << r.reason;
  EXPECT_TRUE(is_run_failure(r));
  EXPECT_LE(r.trajectory.size(), 3000u);

}

TEST(LoopProgress, PhysicalLimitsAreNotRunFailures) {
  ImpactSpec spec = base_spec();
  spec.solver.t_max_scaled = 0.5;  // ends in flight or early contact
  const ImpactResult r = run_impact(spec);
  EXPECT_EQ(r.outcome, Outcome::Unresolved);
  EXPECT_EQ(r.reason.rfind("t_max", 0), 0u) << r.reason;
  EXPECT_FALSE(is_run_failure(r));
}

TEST(LoopProgress, FixedRk4HonoursTheStepBudget) {
  ImpactSpec spec = base_spec();
  spec.solver.method = SolverMethod::FixedRk4;
  spec.solver.max_steps = 10;
  const ImpactResult r = run_impact(spec);
  EXPECT_EQ(r.outcome, Outcome::Unresolved);
  EXPECT_NE(r.reason.find("step limit reached (10 steps)"), std::string::npos) << r.reason;
  EXPECT_TRUE(is_run_failure(r));
}

// A right-hand side that fails (non-zero return) after a few evaluations, or turns non-finite.
class FailingOde : public detail::DiscOde {
 public:
  FailingOde(const DrftForceModel& m, int fail_after, bool nan) : DiscOde(m, 1e-2), left_(fail_after), nan_(nan) {}
  int rhs(double t, const double* y, double* ydot) override {
    const int rc = DiscOde::rhs(t, y, ydot);
    if (--left_ > 0) return rc;
    if (nan_) {
      ydot[4] = std::numeric_limits<double>::quiet_NaN();
      return 0;
    }
    return -1;
  }

 private:
  int left_;
  bool nan_;
};

TEST(FixedRk4Stepper, FailingRightHandSideStopsTheStep) {
  const ImpactSpec spec = base_spec();
  const DrftForceModel model(scale_medium(spec.medium, spec.projectile), spec.solver.integration);
  for (const bool nan : {false, true}) {
    FailingOde ode(model, 9, nan);
    auto stepper = detail::make_rk4_stepper(ode, spec.solver);
    stepper->begin_impact();
    ScaledState s;
    s.z = -1.0;
    s.vx = 10;
    s.vz = 10;
    stepper->start(0.0, s);
    const detail::StepReport r = stepper->advance(1.0);
    EXPECT_EQ(r.status, detail::StepStatus::Failure);
    EXPECT_NE(r.message.find(nan ? "non-finite right-hand side" : "right-hand side returned -1"), std::string::npos)
        << r.message;
    EXPECT_LT(r.t, 1.0);
    EXPECT_TRUE(std::isfinite(r.state.vz));
  }
}

}  // namespace
}  // namespace drft
