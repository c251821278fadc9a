// Exact Froude scaling across gravities (design §2.4, §6.3, D3).
//
// Independent answer: the scaling law. Built from SI inputs (speed_mps = Fr sqrt(g R) through the
// config reader) at 9.81, 1.62 and 6.27e-5 m/s^2, converted to SI with to_si and back to
// (x/R, z/R, t sqrt(g/R)) here, the trajectories must coincide and the outcomes be identical.
// Negative control: the same SPEED (not Fr) on Earth and Moon must differ.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/solver/impact_output.hpp"

namespace drft {
namespace {

const double kRadius = 0.00808;

nlohmann::json config(double g, double speed_mps, double angle_deg,
                      const nlohmann::json& medium = "generic_li2013") {
  return {{"gravity", g},
          {"projectile", {{"radius_m", kRadius}, {"density_kgpm3", 2500}}},
          {"medium", medium},
          {"launch", {{"speed_mps", speed_mps}, {"angle_deg", angle_deg}}},
          {"output", {{"trajectory", true}, {"sample_every_scaled", 0.01}}}};
}

struct Back {
  double t, x, z;  // t sqrt(g/R), x/R, z/R from SI
};

std::vector<Back> to_scaled_from_si(const ImpactSpec& spec, const ImpactResult& r) {
  const double g = spec.gravity_mps2, R = spec.projectile.radius_m;
  std::vector<Back> out;
  for (const auto& p : r.trajectory) {
    const SiState si = to_si(p.t_scaled, p.state, g, R);
    out.push_back({si.t_s * std::sqrt(g / R), si.x_m / R, si.z_m / R});
  }
  return out;
}

const double kGravities[] = {9.81, 1.62, 6.27e-5};

void expect_collapse(const nlohmann::json& medium) {
  const std::string dir = std::string(DRFT_SOURCE_DIR) + "/data/configs";
  struct Case {
    double fr, angle;
  };
  const Case cases[] = {{24.87, 45}, {3.553, 20}, {3.553, 70}, {24.87, 20}, {24.87, 70}, {8.0, 30}};
  for (const auto& c : cases) {
    std::vector<ImpactSpec> specs;
    std::vector<ImpactResult> results;
    for (double g : kGravities) {
      const double speed = c.fr * std::sqrt(g * kRadius);
      specs.push_back(read_impact_config(config(g, speed, c.angle, medium), dir));
      EXPECT_NEAR(specs.back().launch.froude, c.fr, 1e-13 * c.fr);
      results.push_back(run_impact(specs.back()));
    }
    const std::vector<Back> ref = to_scaled_from_si(specs[0], results[0]);
    ASSERT_GT(ref.size(), 10u);
    for (std::size_t k = 1; k < specs.size(); ++k) {
      const ImpactResult& r = results[k];
      EXPECT_EQ(r.outcome, results[0].outcome) << "Fr " << c.fr << " angle " << c.angle << " g " << kGravities[k];
      EXPECT_NEAR(r.max_depth_over_radius, results[0].max_depth_over_radius, 1e-9);
      const std::vector<Back> other = to_scaled_from_si(specs[k], r);
      ASSERT_EQ(other.size(), ref.size()) << "Fr " << c.fr << " angle " << c.angle << " g " << kGravities[k];
      double worst = 0;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        worst = std::max({worst, std::fabs(other[i].t - ref[i].t) / (1 + std::fabs(ref[i].t)),
                          std::fabs(other[i].x - ref[i].x) / (1 + std::fabs(ref[i].x)),
                          std::fabs(other[i].z - ref[i].z) / (1 + std::fabs(ref[i].z))});
      }
      EXPECT_LE(worst, 1e-9) << "Fr " << c.fr << " angle " << c.angle << " g " << kGravities[k];
    }
  }
}

TEST(FroudeCollapse, SameFroudeSamePathAtThreeGravities) { expect_collapse("generic_li2013"); }

// lambda(u) depends on the element's normal speed in Froude units only: the collapse stays exact.
TEST(FroudeCollapse, SpeedDependentLambdaKeepsTheCollapse) {
  nlohmann::json medium = nlohmann::json::parse(
      std::ifstream(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json"));
  medium["lambda"] = 3.0;
  medium["lambda_speed"] = {{"exponent", 0.3}, {"reference_froude", 2.0}};
  expect_collapse(medium);
}

TEST(FroudeCollapse, SameSpeedDiffersBetweenEarthAndMoon) {
  // Negative control: the scaling is in Fr, not speed. 3 m/s is Fr 10.7 on Earth but Fr 26.3 on the Moon.
  const std::string dir = std::string(DRFT_SOURCE_DIR) + "/data/configs";
  for (double angle : {30.0, 45.0, 60.0}) {
    const ImpactResult e = run_impact(read_impact_config(config(9.81, 3.0, angle), dir));
    const ImpactResult m = run_impact(read_impact_config(config(1.62, 3.0, angle), dir));
    const bool differ = e.outcome != m.outcome ||
                        std::fabs(e.max_depth_over_radius - m.max_depth_over_radius) > 0.05 * e.max_depth_over_radius;
    EXPECT_TRUE(differ) << angle << ": " << to_string(e.outcome) << " " << e.max_depth_over_radius << " vs "
                        << to_string(m.outcome) << " " << m.max_depth_over_radius;
  }
}

}  // namespace
}  // namespace drft
