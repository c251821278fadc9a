// Reading map configs: grid, gravities, speeds, refinement, and one-line errors naming the path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/campaign/map_grid.hpp"
#include "drft/solver/map_spec.hpp"

namespace drft {
namespace {

Json base_config() {
  return Json::parse(R"({
    "gravity": ["earth", "moon", 2.5],
    "projectile": {"radius_m": 0.00808, "density_kgpm3": 2500},
    "medium": "generic_li2013",
    "map": {"froude": {"min": 3.553, "max": 24.87, "count": 65}, "angle_deg": {"min": 20, "max": 70, "count": 55}}
  })");
}

std::string error_of(const Json& config, bool force = false) {
  try {
    read_map_config(config, "", force);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MapSpec, ReadsTheGridAndGravities) {
  const MapSpec s = read_map_config(base_config(), "", false);
  ASSERT_EQ(s.gravities_mps2.size(), 3u);
  EXPECT_DOUBLE_EQ(s.gravities_mps2[1], 1.62);
  EXPECT_DOUBLE_EQ(s.gravities_mps2[2], 2.5);
  EXPECT_EQ(s.gravity_labels[0], "earth");
  EXPECT_EQ(s.gravity_labels[2], "");
  const MapGrid grid = map_grid(s);
  EXPECT_EQ(grid.size(), 3u * 55u * 65u);
  EXPECT_DOUBLE_EQ(grid.froude().front(), 3.553);
  EXPECT_DOUBLE_EQ(grid.froude().back(), 24.87);
  EXPECT_NEAR(grid.angle_deg()[1] - grid.angle_deg()[0], 50.0 / 54.0, 1e-12);
  EXPECT_EQ(s.refine.mode, RefineMode::Full);
  EXPECT_FALSE(s.base.output.trajectory);
}

TEST(MapSpec, SpeedsAreFroudeScaledWithTheReferenceGravity) {
  Json c = base_config();
  c["map"].erase("froude");
  c["map"]["speed_mps"] = {{"min", 1.0}, {"max", 7.0}, {"count", 13}};
  const MapSpec s = read_map_config(c, "", false);
  EXPECT_NEAR(s.froude.min, 1.0 / std::sqrt(9.81 * 0.00808), 1e-12);
  EXPECT_NEAR(s.froude.max, 7.0 / std::sqrt(9.81 * 0.00808), 1e-12);
  EXPECT_NEAR(s.froude.max, 24.87, 0.01);  // the seed paper's 7 m/s <-> Fr 24.87
  c["map"]["speed_mps"]["reference_gravity"] = "moon";
  EXPECT_NEAR(read_map_config(c, "", false).froude.min, 1.0 / std::sqrt(1.62 * 0.00808), 1e-12);
}

TEST(MapSpec, BadSpecsNameThePath) {
  Json c = base_config();
  c["map"]["froude"]["count"] = 0;
  EXPECT_NE(error_of(c).find("map.froude.count = 0"), std::string::npos) << error_of(c);

  c = base_config();
  c["map"]["angle_deg"]["min"] = 80;
  EXPECT_NE(error_of(c).find("map.angle_deg.max = 70: must be >= min"), std::string::npos) << error_of(c);

  c = base_config();
  c["map"]["froude"]["max"] = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of(c).find("map.froude.max"), std::string::npos) << error_of(c);

  c = base_config();
  c["map"]["angle_deg"]["max"] = 95;
  EXPECT_NE(error_of(c).find("map.angle_deg.max = 95"), std::string::npos) << error_of(c);

  c = base_config();
  c["gravity"] = {"earth", "pluto"};
  EXPECT_NE(error_of(c).find("gravity[1] = \"pluto\""), std::string::npos) << error_of(c);

  c = base_config();
  c["map"]["refine"] = {{"mode", "adaptive"}, {"coarse_step", 6}};
  EXPECT_NE(error_of(c).find("map.refine.coarse_step = 6: must be a power of 2"), std::string::npos);

  c = base_config();
  c["map"]["froud"] = 1;
  EXPECT_NE(error_of(c).find("map.froud"), std::string::npos) << error_of(c);

  c = base_config();
  c["map"]["speed_mps"] = {{"min", 1.0}, {"max", 7.0}, {"count", 13}};
  EXPECT_NE(error_of(c).find("map.speed_mps"), std::string::npos) << error_of(c);
}

TEST(MapSpec, HugeGridsNeedForce) {
  Json c = base_config();
  c["map"]["froude"]["count"] = 1000000;
  c["map"]["angle_deg"]["count"] = 100;
  const std::string e = error_of(c);
  EXPECT_NE(e.find("map.angle_deg.count x map.froude.count x gravity"), std::string::npos) << e;
  EXPECT_NE(e.find("--force"), std::string::npos) << e;
  EXPECT_EQ(error_of(c, true), "");
}

TEST(MapSpec, GridsAboveTheHardLimitAreRefusedEvenWithForce) {
  Json c = base_config();
  c["map"]["froude"]["count"] = 1000000;
  c["map"]["angle_deg"]["count"] = 1000;
  const std::string e = error_of(c, true);
  EXPECT_NE(e.find("cells: at most 1e9 cells, even with --force"), std::string::npos) << e;
}

TEST(MapSpec, AxisValuesAreEvenAndHitTheEnds) {
  const std::vector<double> v = axis_values({20, 70, 11});
  ASSERT_EQ(v.size(), 11u);
  EXPECT_DOUBLE_EQ(v[0], 20);
  EXPECT_DOUBLE_EQ(v[5], 45);
  EXPECT_DOUBLE_EQ(v[10], 70);
  EXPECT_EQ(axis_values({5, 5, 1}), std::vector<double>{5});
}

}  // namespace
}  // namespace drft
