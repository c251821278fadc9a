// Solver robustness sweep: a coarse grid widened past the defaults (Fr 0.5-60, launch angles
// 5-90 deg, a stiff, the generic and a soft medium, spin on and off, launch heights 0 and > 0).
// Every case must end with a classified outcome, or `unresolved` with a non-empty reason:
// never an exception, a crash, a hang, or a non-finite number in the results.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/medium.hpp"

namespace drft {
namespace {

struct NamedMedium {
  std::string name;
  Medium medium;
};

// generic_li2013 with zeta0 scaled by `zeta_factor` and lambda replaced (when >= 0).
Medium scaled_medium(double zeta_factor, double lambda) {
  const Medium base = load_medium_file(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json");
  nlohmann::json j = medium_to_json(base);
  j["alpha"]["zeta0_kgpm3"] = j["alpha"]["zeta0_kgpm3"].get<double>() * zeta_factor;
  if (lambda >= 0) j["lambda"] = lambda;
  return resolve_medium(j, "medium", "");
}

bool finite(const ScaledState& s) {
  for (double v : s.to_array())
    if (!std::isfinite(v)) return false;
  return true;
}

// Empty when every number in the result is finite, else what is not.
std::string non_finite(const ImpactResult& r) {
  if (!std::isfinite(r.max_depth_over_radius)) return "max_depth_over_radius";
  if (!std::isfinite(r.t_max_depth_scaled)) return "t_max_depth_scaled";
  if (!std::isfinite(r.x_at_max_depth)) return "x_at_max_depth";
  if (!std::isfinite(r.first_contact_time_scaled)) return "first_contact_time_scaled";
  if (!std::isfinite(r.end_time_scaled)) return "end_time_scaled";
  if (!finite(r.final_state)) return "final_state";
  if (!std::isfinite(r.stats.wall_seconds)) return "stats.wall_seconds";
  for (const auto& e : r.events) {
    if (!std::isfinite(e.t_scaled) || !finite(e.state)) return "event " + e.name;
  }
  for (const auto& s : r.trajectory) {
    if (!std::isfinite(s.t_scaled) || !finite(s.state)) return "trajectory sample";
  }
  return "";
}

TEST(SolverRobustness, WideSweepAlwaysClassifiesOrExplains) {
  const std::vector<NamedMedium> media = {
      {"generic_li2013", scaled_medium(1.0, -1)},
      {"stiff_10x_zeta0", scaled_medium(10.0, -1)},
      {"soft_0.1x_zeta0_lambda3", scaled_medium(0.1, 3.0)},
  };
  const std::vector<double> froudes = {0.5, 2.0, 6.0, 15.0, 30.0, 60.0};
  const std::vector<double> angles = {5.0, 20.0, 45.0, 70.0, 90.0};
  const std::vector<double> spins = {0.0, 2.0};     // omega0 sqrt(R/g): off, topspin
  const std::vector<double> heights = {0.0, 3.0};   // lowest point above the surface / R

  std::map<std::string, int> outcomes;
  std::map<std::string, int> reasons;
  int cases = 0;
  double slowest = 0;
  std::string slowest_case;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& m : media) {
    ImpactSpec spec;
    spec.medium = m.medium;
    spec.output.trajectory = true;
    spec.output.sample_every_scaled = 0.05;
    ImpactSolver solver(spec);
    for (double fr : froudes) {
      for (double angle : angles) {
        for (double spin : spins) {
          for (double h : heights) {
            LaunchSpec l;
            l.froude = fr;
            l.angle_rad = deg_to_rad(angle);
            l.spin_scaled = spin;
            l.height_over_radius = h;
            char label[160];
            std::snprintf(label, sizeof label, "%s Fr %g angle %g spin %g h %g", m.name.c_str(), fr, angle, spin,
                          h);
            ++cases;
            ImpactResult r;
            const auto c0 = std::chrono::steady_clock::now();
            try {
              r = solver.solve(l);
            } catch (const std::exception& e) {
              ADD_FAILURE() << label << ": exception escaped: " << e.what();
              continue;
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
            if (wall > slowest) {
              slowest = wall;
              slowest_case = label;
            }
            ++outcomes[to_string(r.outcome)];
            if (r.outcome == Outcome::Unresolved) {
              EXPECT_FALSE(r.reason.empty()) << label << ": unresolved without a reason";
              ++reasons[r.reason.substr(0, r.reason.find(':'))];
            } else {
              EXPECT_TRUE(r.reason.empty()) << label << ": classified " << to_string(r.outcome)
                                            << " with a reason: " << r.reason;
            }
            const std::string bad = non_finite(r);
            EXPECT_TRUE(bad.empty()) << label << ": non-finite " << bad;
            EXPECT_GE(r.max_depth_over_radius, 0.0) << label;
            EXPECT_FALSE(r.events.empty()) << label;
            EXPECT_LT(wall, 10.0) << label << ": took " << wall << " s";
          }
        }
      }
    }
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("robustness sweep: %d cases in %.2f s (slowest %.3f s: %s)\n", cases, total, slowest,
              slowest_case.c_str());
  for (const auto& kv : outcomes) std::printf("  %-12s %d\n", kv.first.c_str(), kv.second);
  for (const auto& kv : reasons) std::printf("  unresolved: %d x %s\n", kv.second, kv.first.c_str());
  EXPECT_EQ(cases, 3 * 6 * 5 * 2 * 2);
  // Each classified outcome appears somewhere on this grid.
  EXPECT_GT(outcomes["ricochet"], 0);
  EXPECT_GT(outcomes["roll_out"] + outcomes["full_stop"], 0);
}

}  // namespace
}  // namespace drft
