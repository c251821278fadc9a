// One impact end to end: free flight, events, symmetry, energy, outcomes (design §3, §5.1, §6.5).
//
// Independent answers: the ballistic closed form (contact time, post-exit flight), symmetry
// (vertical impact, mirror launch), the energy law (mechanical energy never increases), and the
// event-log contract of the issue (order, reasons).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/medium.hpp"

namespace drft {
namespace {

ImpactSpec base_spec() {
  ImpactSpec s;
  s.medium = load_medium_file(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json");
  s.output.trajectory = true;
  s.output.sample_every_scaled = 0.01;
  return s;
}

LaunchSpec launch(double fr, double angle_deg, double h = 0.0) {
  LaunchSpec l;
  l.froude = fr;
  l.angle_rad = deg_to_rad(angle_deg);
  l.height_over_radius = h;
  return l;
}

ImpactResult solve(ImpactSpec spec, const LaunchSpec& l) {
  spec.launch = l;
  return run_impact(spec);
}

const EventRecord* find_event(const ImpactResult& r, const std::string& name) {
  for (const auto& e : r.events)
    if (e.name == name) return &e;
  return nullptr;
}

// Scaled mechanical energy: kinetic + rotational (I = k m R^2) + potential (z down: -z).
double energy(const ScaledState& s, double k) {
  return 0.5 * (s.vx * s.vx + s.vz * s.vz) + 0.5 * k * s.omega * s.omega - s.z;
}

TEST(ImpactFlight, ContactTimeMatchesBallisticClosedForm) {
  const ImpactSpec spec = base_spec();
  for (double h : {0.5, 2.0, 10.0}) {
    for (double angle : {20.0, 45.0, 80.0}) {
      const double fr = 7.0;
      const LaunchSpec l = launch(fr, angle, h);
      const ImpactResult r = solve(spec, l);
      const double vx = fr * std::cos(l.angle_rad), vz = fr * std::sin(l.angle_rad);
      const double t_c = -vz + std::sqrt(vz * vz + 2.0 * h);  // lowest point falls h with g = 1
      ASSERT_GE(r.events.size(), 2u);
      EXPECT_EQ(r.events[1].name, "surface_entry");
      EXPECT_NEAR(r.events[1].t_scaled, t_c, 1e-9) << "h " << h << " angle " << angle;
      EXPECT_NEAR(r.first_contact_time_scaled, t_c, 1e-9);
      const ScaledState& s = r.events[1].state;
      EXPECT_NEAR(s.x, vx * t_c, 1e-9);
      EXPECT_NEAR(s.z, -1.0, 1e-12);
      EXPECT_NEAR(s.vz, vz + t_c, 1e-9);
      EXPECT_NEAR(s.vx, vx, 1e-12);
      // Every sample before contact lies on x = vx t, z = -1 - h + vz t + t^2/2.
      int n_flight = 0;
      for (const auto& p : r.trajectory) {
        if (p.t_scaled >= t_c) break;
        ++n_flight;
        const double t = p.t_scaled;
        EXPECT_NEAR(p.state.x, vx * t, 1e-12 * (1 + vx * t));
        EXPECT_NEAR(p.state.z, -1.0 - h + vz * t + 0.5 * t * t, 1e-12 * (1 + h));
        EXPECT_NEAR(p.state.vz, vz + t, 1e-12 * (1 + vz));
      }
      EXPECT_GE(n_flight, 1);
    }
  }
}

TEST(ImpactSymmetry, VerticalImpactStaysOnAxisWithoutSpin) {
  // design §6.5: theta = 90 deg, omega0 = 0 keeps x_c = 0 and omega = 0 at all times.
  // (cos(pi/2) = 6.1e-17 in floating point, so allow round-off-sized drift only.)
  const ImpactSpec spec = base_spec();
  for (double fr : {3.553, 12.0, 24.87}) {
    const ImpactResult r = solve(spec, launch(fr, 90.0));
    ASSERT_FALSE(r.trajectory.empty());
    double worst_x = 0, worst_w = 0;
    for (const auto& p : r.trajectory) {
      worst_x = std::max(worst_x, std::fabs(p.state.x));
      worst_w = std::max(worst_w, std::fabs(p.state.omega));
    }
    EXPECT_LE(worst_x, 1e-12) << "Fr " << fr;
    EXPECT_LE(worst_w, 1e-12) << "Fr " << fr;
    EXPECT_LE(std::fabs(r.final_state.x), 1e-12);
    EXPECT_LE(std::fabs(r.final_state.omega), 1e-12);
    EXPECT_NE(r.outcome, Outcome::Unresolved) << r.reason;
    // A vertical impact neither travels nor ricochets sideways: it stops in its crater.
    EXPECT_EQ(r.outcome, Outcome::FullStop) << "Fr " << fr;
  }
}

// Largest mirror mismatch over the trajectory samples of a (+x, -x) launch pair.
struct MirrorCheck {
  bool same_outcome = false, same_events = false, same_samples = false;
  double depth_diff = 0, worst = 0;
};
MirrorCheck mirror_pair(const ImpactSpec& spec, double fr, double angle) {
  LaunchSpec plus = launch(fr, angle), minus = plus;
  minus.direction = -1;
  const ImpactResult a = solve(spec, plus), b = solve(spec, minus);
  MirrorCheck m;
  m.same_outcome = a.outcome == b.outcome;
  m.depth_diff = std::fabs(a.max_depth_over_radius - b.max_depth_over_radius);
  m.same_samples = a.trajectory.size() == b.trajectory.size();
  m.same_events = a.events.size() == b.events.size();
  for (std::size_t i = 0; m.same_events && i < a.events.size(); ++i) {
    m.same_events = a.events[i].name == b.events[i].name;
  }
  const std::size_t n = std::min(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < n; ++i) {
    const ScaledState &p = a.trajectory[i].state, &q = b.trajectory[i].state;
    m.worst = std::max({m.worst, std::fabs(a.trajectory[i].t_scaled - b.trajectory[i].t_scaled),
                        std::fabs(p.x + q.x), std::fabs(p.z - q.z), std::fabs(p.vx + q.vx),
                        std::fabs(p.vz - q.vz), std::fabs(p.omega + q.omega), std::fabs(p.phi + q.phi)});
  }
  return m;
}

const std::vector<std::pair<double, double>> kMirrorCases{{24.87, 45}, {5.0, 70},   {24.87, 20}, {8.0, 30},
                                                          {3.553, 20}, {3.553, 70}, {24.87, 70}, {12.0, 50}};

TEST(ImpactSymmetry, MirrorLaunchMirrorsTrajectoryWithinIntegratorTolerance) {
  // design §6.5: launching toward -x mirrors the trajectory (x -> -x, omega -> -omega).
  // Here to the integrator's tolerance (rtol 1e-6 on states of size ~Fr), in both integration modes.
  for (IntegrationMode mode : {IntegrationMode::Arc, IntegrationMode::Polygon}) {
    ImpactSpec spec = base_spec();
    spec.solver.integration.mode = mode;
    for (const auto& c : kMirrorCases) {
      const MirrorCheck m = mirror_pair(spec, c.first, c.second);
      EXPECT_TRUE(m.same_outcome) << c.first << " " << c.second;
      EXPECT_TRUE(m.same_events) << c.first << " " << c.second;
      EXPECT_TRUE(m.same_samples) << c.first << " " << c.second;
      EXPECT_LE(m.depth_diff, 1e-5) << c.first << " " << c.second;
      EXPECT_LE(m.worst, 1e-3) << c.first << " " << c.second << " mode " << static_cast<int>(mode);
    }
  }
}

TEST(ImpactSymmetry, MirrorLaunchMirrorsTrajectoryTo1e9) {
  // The force model evaluates every state in the canonical (+x) frame, so it is exactly
  // mirror-symmetric, and with Adams (no Newton linear algebra) the mirrored run is the
  // exact image of the original (negation commutes with IEEE rounding). BDF's dense linear
  // algebra in SUNDIALS 6.4 leaves ~1e-18 differences that grow to the tolerance level,
  // covered by the test above.
  for (IntegrationMode mode : {IntegrationMode::Arc, IntegrationMode::Polygon}) {
    ImpactSpec spec = base_spec();
    spec.solver.method = SolverMethod::Adams;
    spec.solver.integration.mode = mode;
    for (const auto& c : kMirrorCases) {
      const MirrorCheck m = mirror_pair(spec, c.first, c.second);
      EXPECT_TRUE(m.same_outcome && m.same_events && m.same_samples) << c.first << " " << c.second;
      EXPECT_LE(m.depth_diff, 1e-9) << c.first << " " << c.second << " mode " << static_cast<int>(mode);
      EXPECT_LE(m.worst, 1e-9) << c.first << " " << c.second << " mode " << static_cast<int>(mode);
    }
  }
}

TEST(ImpactEnergy, MechanicalEnergyNeverIncreases) {
  // dE/dt = power of the DRFT forces <= 0 (design §6.5); allow only integrator-tolerance growth.
  ImpactSpec spec = base_spec();
  spec.output.sample_every_scaled = 0.002;
  const double k = spec.projectile.inertia_factor;
  for (const auto& c : std::vector<std::pair<double, double>>{
           {24.87, 45}, {3.553, 20}, {3.553, 70}, {24.87, 20}, {24.87, 70}, {10.0, 35}}) {
    const ImpactResult r = solve(spec, launch(c.first, c.second));
    ASSERT_GT(r.trajectory.size(), 2u);
    const double e0 = energy(r.trajectory.front().state, k);
    const double tol = 1e-6 * e0;  // rtol 1e-6 on the state
    double running_min = e0, worst_rise = 0;
    for (const auto& p : r.trajectory) {
      const double e = energy(p.state, k);
      worst_rise = std::max(worst_rise, e - running_min);
      running_min = std::min(running_min, e);
    }
    EXPECT_LE(worst_rise, tol) << "Fr " << c.first << " angle " << c.second;
    // Energy was actually dissipated in contact (the test can fail the other way too).
    EXPECT_LT(energy(r.final_state, k), e0 - 0.1) << "Fr " << c.first << " angle " << c.second;
  }
}

TEST(ImpactRicochet, PostExitFlightIsExactlyBallistic) {
  ImpactSpec spec = base_spec();
  spec.output.sample_every_scaled = 0.005;
  int ricochets = 0;
  for (const auto& c : std::vector<std::pair<double, double>>{{24.87, 20}, {20.0, 22}, {15.0, 20}}) {
    const ImpactResult r = solve(spec, launch(c.first, c.second));
    if (r.outcome != Outcome::Ricochet) {
      continue;
    }
    ++ricochets;
    const EventRecord* exit = find_event(r, "surface_exit");
    ASSERT_NE(exit, nullptr);
    EXPECT_EQ(r.events.back().name, "surface_exit");
    const ScaledState& e = exit->state;
    EXPECT_NEAR(e.depth(), 0.0, 1e-9);
    EXPECT_LT(e.vz, 0.0);  // moving up
    int n_after = 0;
    for (const auto& p : r.trajectory) {
      const double t = p.t_scaled - exit->t_scaled;
      if (t <= 0) continue;
      ++n_after;
      EXPECT_NEAR(p.state.x, e.x + e.vx * t, 1e-12 * (1 + std::fabs(e.x)));
      EXPECT_NEAR(p.state.z, e.z + e.vz * t + 0.5 * t * t, 1e-12 * (1 + std::fabs(e.z)));
      EXPECT_EQ(p.state.vx, e.vx);
      EXPECT_NEAR(p.state.vz, e.vz + t, 1e-12 * (1 + std::fabs(e.vz)));
      EXPECT_EQ(p.state.omega, e.omega);
      EXPECT_NEAR(p.state.phi, e.phi + e.omega * t, 1e-12 * (1 + std::fabs(e.phi)));
      EXPECT_LE(p.state.depth(), 1e-12);  // above the surface until it lands
    }
    // The flight back to the surface lasts 2 |vz_exit| (apex and back): samples cover it.
    EXPECT_GE(n_after, static_cast<int>(2 * std::fabs(e.vz) / 0.005) - 2);
  }
  EXPECT_GE(ricochets, 1) << "no ricochet among the grazing fast cases";
}

TEST(ImpactEvents, LogOrderAndReasons) {
  const ImpactSpec spec = base_spec();
  for (double fr : {3.553, 10.0, 24.87}) {
    for (double angle : {20.0, 45.0, 70.0}) {
      const ImpactResult r = solve(spec, launch(fr, angle));
      ASSERT_GE(r.events.size(), 3u);
      EXPECT_EQ(r.events[0].name, "launch");
      EXPECT_EQ(r.events[1].name, "surface_entry");
      for (std::size_t i = 1; i < r.events.size(); ++i) {
        EXPECT_GE(r.events[i].t_scaled, r.events[i - 1].t_scaled);
      }
      const std::string last = r.events.back().name;
      switch (r.outcome) {
        case Outcome::Ricochet: EXPECT_EQ(last, "surface_exit"); break;
        case Outcome::RollOut:
        case Outcome::FullStop: EXPECT_EQ(last, "rest"); break;
        case Outcome::Unresolved: ADD_FAILURE() << "unresolved: " << r.reason; break;
      }
      if (r.outcome != Outcome::Unresolved) {
        EXPECT_TRUE(r.reason.empty()) << r.reason;
      }
      EXPECT_NE(find_event(r, "max_depth"), nullptr);
      // The recorded maximum depth is the largest depth of any sample (within sampling).
      double sampled = 0;
      for (const auto& p : r.trajectory) sampled = std::max(sampled, p.state.depth());
      EXPECT_GE(r.max_depth_over_radius, sampled - 1e-9);
      EXPECT_NEAR(r.end_time_scaled, r.events.back().t_scaled, 1e-12);
      EXPECT_GE(r.stats.rhs_evals, 1);
    }
  }
}

TEST(ImpactEvents, TinyTimeLimitIsUnresolvedWithReason) {
  ImpactSpec spec = base_spec();
  spec.solver.t_max_scaled = 0.01;
  {
    const ImpactResult r = solve(spec, launch(24.87, 45));  // in contact from t = 0
    EXPECT_EQ(r.outcome, Outcome::Unresolved);
    EXPECT_FALSE(r.reason.empty());
    EXPECT_EQ(r.events.back().name, "t_max");
    EXPECT_NEAR(r.end_time_scaled, 0.01, 1e-12);
  }
  {
    const ImpactResult r = solve(spec, launch(3.0, 45, 5.0));  // still flying at t_max
    EXPECT_EQ(r.outcome, Outcome::Unresolved);
    EXPECT_FALSE(r.reason.empty());
    EXPECT_EQ(r.first_contact_time_scaled, -1);
  }
  {  // a step budget too small is unresolved too, never silently classified
    ImpactSpec s2 = base_spec();
    s2.solver.max_steps = 5;
    const ImpactResult r = solve(s2, launch(3.553, 70));
    EXPECT_EQ(r.outcome, Outcome::Unresolved);
    EXPECT_FALSE(r.reason.empty());
  }
}

TEST(ImpactOutput, SamplingDoesNotChangeTheAnswer) {
  // Regression: before initial_step_scaled existed, Fr 18.541515625 at 39.4444444444 deg with
  // atol 1e-10 gave a different max depth with output off.
  struct Case {
    double fr, angle, atol;
  };
  const Case cases[] = {{18.541515625, 39.4444444444, 1e-10}, {24.87, 45, 1e-8}, {3.553, 70, 1e-8}, {24.87, 20, 1e-8}};
  for (const auto& c : cases) {
    ImpactSpec spec = base_spec();
    spec.solver.atol_scaled = c.atol;
    std::vector<ImpactResult> runs;
    spec.output.trajectory = false;
    runs.push_back(solve(spec, launch(c.fr, c.angle)));
    spec.output.trajectory = true;
    for (double every : {0.001, 0.01, 0.1, 1.0}) {
      spec.output.sample_every_scaled = every;
      runs.push_back(solve(spec, launch(c.fr, c.angle)));
    }
    EXPECT_TRUE(runs[0].trajectory.empty());
    for (std::size_t i = 1; i < runs.size(); ++i) {
      EXPECT_EQ(runs[i].outcome, runs[0].outcome) << c.fr << " " << c.angle << " run " << i;
      EXPECT_NEAR(runs[i].max_depth_over_radius, runs[0].max_depth_over_radius, 1e-6)
          << c.fr << " " << c.angle << " run " << i;
      EXPECT_FALSE(runs[i].trajectory.empty());
    }
  }
}

TEST(ImpactSolverReuse, SameAnswerAsFreshSolver) {
  ImpactSpec spec = base_spec();
  spec.output.trajectory = false;
  ImpactSolver solver(spec);
  for (const auto& c : std::vector<std::pair<double, double>>{{24.87, 45}, {3.553, 70}, {24.87, 45}}) {
    const ImpactResult a = solver.solve(launch(c.first, c.second));
    const ImpactResult b = solve(spec, launch(c.first, c.second));
    EXPECT_EQ(a.outcome, b.outcome);
    EXPECT_EQ(a.max_depth_over_radius, b.max_depth_over_radius);
    EXPECT_EQ(a.stats.rhs_evals, b.stats.rhs_evals);
  }
}

// The fixed-size LU and the 6 x 6 matrix loops (tuning.small_dense_solver) against SUNDIALS' dense
// solver and matrix operations: the same algorithm and arithmetic, so the same steps and the same
// answer bit for bit, corners and middle of the default grid.
TEST(ImpactSolverReuse, SmallDenseSolverEqualsTheLibraryBitForBit) {
  ImpactSpec lean = base_spec(), library = base_spec();
  lean.output.trajectory = library.output.trajectory = false;
  library.solver.cvode.small_dense_solver = false;
  ImpactSolver a(lean), b(library);
  for (const auto& c : std::vector<std::pair<double, double>>{{3.553, 20}, {3.553, 70}, {24.87, 20}, {24.87, 70}, {10, 45}}) {
    const ImpactResult ra = a.solve(launch(c.first, c.second)), rb = b.solve(launch(c.first, c.second));
    EXPECT_EQ(ra.outcome, rb.outcome);
    EXPECT_EQ(ra.stats.steps, rb.stats.steps);
    EXPECT_EQ(ra.stats.lin_setups, rb.stats.lin_setups);
    EXPECT_EQ(ra.max_depth_over_radius, rb.max_depth_over_radius) << c.first << " " << c.second;
    EXPECT_EQ(ra.final_state.x, rb.final_state.x);
    EXPECT_EQ(ra.final_state.vx, rb.final_state.vx);
    EXPECT_EQ(ra.final_state.omega, rb.final_state.omega);
  }
}

// The velocities' absolute tolerance (velocity_atol_factor) against an explicit equal one: a factor
// of 1 takes the same steps bit for bit as every component at atol_scaled; the default factor gives
// the same outcome and max depth within 1e-4 R of a run 100x tighter on every component.
TEST(ImpactSolverReuse, VelocityToleranceFactor) {
  ImpactSpec looser = base_spec(), equal = base_spec(), tight = base_spec();
  looser.output.trajectory = equal.output.trajectory = tight.output.trajectory = false;
  equal.solver.velocity_atol_factor = 1.0;
  tight.solver.velocity_atol_factor = 1.0;
  tight.solver.rtol *= 1e-2;
  tight.solver.atol_scaled *= 1e-2;
  ImpactSolver a(looser), b(equal), c(tight);
  for (const auto& k : std::vector<std::pair<double, double>>{{3.553, 20}, {3.553, 70}, {24.87, 20}, {24.87, 70}, {10, 45}}) {
    const ImpactResult ra = a.solve(launch(k.first, k.second)), rb = b.solve(launch(k.first, k.second)),
                       rc = c.solve(launch(k.first, k.second));
    EXPECT_EQ(ra.outcome, rc.outcome) << k.first << " " << k.second;
    EXPECT_NEAR(ra.max_depth_over_radius, rc.max_depth_over_radius, 1e-4) << k.first << " " << k.second;
    EXPECT_NEAR(rb.max_depth_over_radius, rc.max_depth_over_radius, 1e-4) << k.first << " " << k.second;
    EXPECT_LT(ra.stats.steps, rb.stats.steps) << k.first << " " << k.second;
  }
}

}  // namespace
}  // namespace drft
