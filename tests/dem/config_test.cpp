// Config errors: one test per rule, each message names the JSON path.
#include <gtest/gtest.h>

#include <string>

#include "drft/common/error.hpp"
#include "drft/dem/dem_config.hpp"

namespace drft::dem {
namespace {

nlohmann::json impact_config() {
  return nlohmann::json::parse(R"({
    "bed": "bed.bed",
    "contact": {"youngs_modulus_pa": 1e8, "poisson_ratio": 0.3, "restitution": 0.5, "friction": 0.5},
    "launch": {"froude": 10, "angle_deg": 45}
  })");
}

// Expect a ConfigError whose message starts with `path` and contains `rule`.
void expect_error(const nlohmann::json& cfg, const std::string& path, const std::string& rule) {
  try {
    read_impact_job(cfg, "");
    FAIL() << "no error for " << path;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
    EXPECT_NE(msg.find(rule), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

TEST(DemConfig, DefaultsAreValid) {
  const ImpactJob job = read_impact_job(impact_config(), "/cfg");
  EXPECT_EQ(job.bed_path, "/cfg/bed.bed");
  EXPECT_NO_THROW(make_contact_law(job.contact));
  EXPECT_EQ(job.contact.damping, DampingModel::Tsuji);
  EXPECT_TRUE(job.resolved.contains("outcome"));
  EXPECT_NO_THROW(make_contact_law(ContactParams{}));
}

TEST(DemConfig, RestitutionMustBeInZeroOne) {
  auto c = impact_config();
  c["contact"]["restitution"] = 0.0;
  expect_error(c, "contact.restitution = 0", "(0, 1]");
  c["contact"]["restitution"] = 1.2;
  expect_error(c, "contact.restitution = 1.2", "(0, 1]");
}

TEST(DemConfig, YoungsModulusMustBePositive) {
  auto c = impact_config();
  c["contact"]["youngs_modulus_pa"] = -5;
  expect_error(c, "contact.youngs_modulus_pa = -5", "> 0");
}

TEST(DemConfig, PoissonRatioMustBeBelowHalf) {
  auto c = impact_config();
  c["contact"]["poisson_ratio"] = 0.5;
  expect_error(c, "contact.poisson_ratio = 0.5", "[0, 0.5)");
}

TEST(DemConfig, FrictionMustBeNonNegative) {
  auto c = impact_config();
  c["contact"]["friction"] = -0.1;
  expect_error(c, "contact.friction = -0.1", ">= 0");
}

TEST(DemConfig, UnknownModelNameListsValidNames) {
  auto c = impact_config();
  c["contact"]["damping"] = "tsuij";
  expect_error(c, "contact.damping = \"tsuij\"", "tsuji, tsuji_legacy");
}

TEST(DemConfig, UnknownKeyIsRejected) {
  auto c = impact_config();
  c["contact"]["frcition"] = 0.3;
  expect_error(c, "contact.frcition", "unknown key");
}

TEST(DemConfig, HookeNeedsStiffness) {
  auto c = impact_config();
  c["contact"]["normal"] = "hooke";
  expect_error(c, "contact.hooke_stiffness_npm", "required");
}

TEST(DemConfig, LinearHistoryNeedsTangentialStiffness) {
  auto c = impact_config();
  c["contact"]["tangential"] = "linear_history";
  expect_error(c, "contact.tangential_stiffness", "linear_history");
}

TEST(DemConfig, RestitutionWithoutRestitutionDampingIsRejected) {
  auto c = impact_config();
  c["contact"]["damping"] = "none";
  expect_error(c, "contact.restitution", "only used with");
}

TEST(DemConfig, LaunchNeedsExactlyOneOfFroudeAndSpeed) {
  auto c = impact_config();
  c["launch"]["speed_mps"] = 2.0;
  expect_error(c, "launch.speed_mps", "exactly one");
  c["launch"].erase("speed_mps");
  c["launch"].erase("froude");
  expect_error(c, "launch.froude", "exactly one");
}

TEST(DemConfig, AngleMustBeInRange) {
  auto c = impact_config();
  c["launch"]["angle_deg"] = 95;
  expect_error(c, "launch.angle_deg = 95", "(0, 90]");
}

TEST(DemConfig, GravityPresetMustBeKnown) {
  auto c = impact_config();
  c["gravity"] = "pluto";
  expect_error(c, "gravity = \"pluto\"", "earth");
}

TEST(DemConfig, BedIsRequired) {
  auto c = impact_config();
  c.erase("bed");
  expect_error(c, "bed", "required");
}

TEST(DemConfig, PlateAnglesAreChecked) {
  auto c = nlohmann::json::parse(R"({"bed": "b.bed", "plate": {"beta_deg": 120}})");
  try {
    read_intrude_job(c, "");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("plate.beta_deg = 120", 0), 0u) << e.what();
  }
}

TEST(DemConfig, BedBoxMustHoldGrains) {
  auto c = nlohmann::json::parse(R"({"box": {"width_m": 0.001}})");
  try {
    read_bed_job(c, "");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("box.width_m", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace drft::dem
