// Config validation: one test per rule, asserting the message ("<path> = <value>: <rule>").
//
// Independent answer: the contract of docs/errors.md (unknown keys rejected with a hint,
// wrong types, out-of-range and non-finite numbers, required keys, choice lists; messages name the
// JSON path, the value and the rule).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/solver/medium.hpp"

namespace drft {
namespace {

using Json = nlohmann::json;

// Message of the ConfigError thrown by f (fails the test when nothing or something else is thrown).
template <class F>
std::string config_error(F&& f, std::string* path = nullptr) {
  try {
    f();
  } catch (const ConfigError& e) {
    if (path) *path = e.path();
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ConfigError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error thrown";
  return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Json minimal() {
  return {{"medium", "generic_li2013"}, {"launch", {{"froude", 10.0}, {"angle_deg", 45}}}};
}

std::string config_dir() { return std::string(DRFT_SOURCE_DIR) + "/data/configs"; }

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::path(DRFT_BUILD_DIR) / "test-out" / "config" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// ---- ConfigReader rules ------------------------------------------------------

TEST(ConfigReaderRules, UnknownKeyWithDidYouMean) {
  const Json j = {{"radius_m", 1.0}, {"raduis_m", 2.0}};
  ConfigReader r(j, "projectile");
  r.number("radius_m", 0.0);
  std::string path;
  const std::string msg = config_error([&] { r.finish(); }, &path);
  EXPECT_EQ(path, "projectile.raduis_m");
  EXPECT_TRUE(has(msg, "projectile.raduis_m: unknown key")) << msg;
  EXPECT_TRUE(has(msg, "did you mean \"radius_m\"?")) << msg;
  EXPECT_TRUE(has(msg, "valid keys: radius_m")) << msg;
}

TEST(ConfigReaderRules, UnknownKeyFarFromAnyKnownHasNoHint) {
  const Json j = {{"radius_m", 1.0}, {"colour", "red"}};
  ConfigReader r(j, "projectile");
  r.number("radius_m", 0.0);
  const std::string msg = config_error([&] { r.finish(); });
  EXPECT_TRUE(has(msg, "projectile.colour: unknown key")) << msg;
  EXPECT_FALSE(has(msg, "did you mean")) << msg;
}

TEST(ConfigReaderRules, WrongType) {
  const Json j = {{"rtol", "small"}, {"flag", 3}, {"name", 5}};
  ConfigReader r(j, "solver");
  EXPECT_EQ(config_error([&] { r.number("rtol", 1e-6, Range::positive()); }),
            "solver.rtol = \"small\": must be a number, not a string");
  EXPECT_EQ(config_error([&] { r.boolean("flag", true); }), "solver.flag = 3: must be true or false, not a number");
  EXPECT_EQ(config_error([&] { r.string("name", ""); }), "solver.name = 5: must be a string, not a number");
}

TEST(ConfigReaderRules, OutOfRange) {
  const Json j = {{"angle_deg", 95}, {"rtol", 0.5}, {"n", 0}};
  ConfigReader r(j, "launch");
  std::string path;
  EXPECT_EQ(config_error([&] { r.require_number("angle_deg", Range::open_closed(0.0, 90.0, "deg")); }, &path),
            "launch.angle_deg = 95: must be in (0, 90] [deg]");
  EXPECT_EQ(path, "launch.angle_deg");
  EXPECT_EQ(config_error([&] { r.number("rtol", 1e-6, Range::open_closed(0.0, 0.1)); }),
            "launch.rtol = 0.5: must be in (0, 0.1]");
  EXPECT_EQ(config_error([&] { r.integer("n", 5, 1, 10); }), "launch.n = 0: must be an integer in [1, 10]");
}

TEST(ConfigReaderRules, NonFinite) {
  const Json j = {{"x", std::numeric_limits<double>::infinity()}, {"y", std::nan("")}};
  ConfigReader r(j, "solver");
  EXPECT_EQ(config_error([&] { r.number("x", 0.0); }), "solver.x = inf: must be a finite number");
  EXPECT_EQ(config_error([&] { r.number("y", 0.0); }), "solver.y = nan: must be a finite number");
}

TEST(ConfigReaderRules, MissingRequiredKey) {
  const Json j = Json::object();
  ConfigReader r(j, "launch");
  std::string path;
  EXPECT_EQ(config_error([&] { r.require_number("angle_deg", Range::open_closed(0.0, 90.0, "deg")); }, &path),
            "launch.angle_deg: required number is missing [deg]");
  EXPECT_EQ(path, "launch.angle_deg");
  EXPECT_EQ(config_error([&] { r.object("sub"); }), "launch.sub: required object is missing");
}

TEST(ConfigReaderRules, ChoiceList) {
  const Json j = {{"method", "euler"}};
  ConfigReader r(j, "solver");
  EXPECT_EQ(config_error([&] { r.choice("method", "bdf", {"bdf", "adams", "fixed_rk4"}); }),
            "solver.method = \"euler\": unknown choice; valid: bdf, adams, fixed_rk4");
}

TEST(ConfigReaderRules, NotAnObject) {
  const Json j = Json::array({1, 2});
  EXPECT_EQ(config_error([&] { ConfigReader r(j, "solver"); }), "solver = [1,2]: must be a JSON object");
}

// ---- read_impact_config rules --------------------------------------------------

TEST(ImpactConfigRules, MinimalConfigIsValid) {
  const ImpactSpec s = read_impact_config(minimal(), config_dir());
  EXPECT_EQ(s.gravity_mps2, 9.81);
  EXPECT_EQ(s.launch.froude, 10.0);
  EXPECT_NEAR(s.medium.zeta0(), 60000.0, 1e-9);
}

TEST(ImpactConfigRules, NegativeRadius) {
  Json j = minimal();
  j["projectile"] = {{"radius_m", -0.01}};
  std::string path;
  const std::string msg = config_error([&] { read_impact_config(j, config_dir()); }, &path);
  EXPECT_EQ(path, "projectile.radius_m");
  EXPECT_EQ(msg, "projectile.radius_m = -0.01: must be in (0, 100) [m]");
}

TEST(ImpactConfigRules, AngleZeroAndNinetyFiveRejectedNinetyAccepted) {
  for (double a : {0.0, 95.0, -10.0}) {
    Json j = minimal();
    j["launch"]["angle_deg"] = a;
    const std::string msg = config_error([&] { read_impact_config(j, config_dir()); });
    EXPECT_TRUE(has(msg, "launch.angle_deg = ")) << msg;
    EXPECT_TRUE(has(msg, ": must be in (0, 90] [deg]")) << msg;
  }
  Json j = minimal();
  j["launch"]["angle_deg"] = 90;
  EXPECT_NO_THROW(read_impact_config(j, config_dir()));
}

TEST(ImpactConfigRules, BothFroudeAndSpeed) {
  Json j = minimal();
  j["launch"]["speed_mps"] = 3.0;
  std::string path;
  const std::string msg = config_error([&] { read_impact_config(j, config_dir()); }, &path);
  EXPECT_EQ(path, "launch.speed_mps");
  EXPECT_EQ(msg, "launch.speed_mps = 3.0: give either froude or speed_mps, not both (on the command line: --unset "
                 "launch.froude --set launch.speed_mps=...)");
}

TEST(ImpactConfigRules, NeitherFroudeNorSpeed) {
  Json j = minimal();
  j["launch"].erase("froude");
  const std::string msg = config_error([&] { read_impact_config(j, config_dir()); });
  EXPECT_TRUE(has(msg, "launch.froude")) << msg;
  EXPECT_TRUE(has(msg, "required")) << msg;
}

TEST(ImpactConfigRules, DensityAndMassBothGiven) {
  Json j = minimal();
  j["projectile"] = {{"density_kgpm3", 2500}, {"mass_per_length_kgpm", 0.5}};
  std::string path;
  const std::string msg = config_error([&] { read_impact_config(j, config_dir()); }, &path);
  EXPECT_EQ(path, "projectile.mass_per_length_kgpm");
  EXPECT_EQ(msg, "projectile.mass_per_length_kgpm = 0.5: give either density_kgpm3 or mass_per_length_kgpm, not both "
                 "(on the command line: --unset projectile.density_kgpm3 --set projectile.mass_per_length_kgpm=...)");
}

TEST(ImpactConfigRules, UnknownGravityPreset) {
  Json j = minimal();
  j["gravity"] = "jupiter";
  std::string path;
  const std::string msg = config_error([&] { read_impact_config(j, config_dir()); }, &path);
  EXPECT_EQ(path, "gravity");
  EXPECT_TRUE(has(msg, "gravity = \"jupiter\": unknown gravity preset; valid: ")) << msg;
  for (const char* name : {"earth", "moon", "mars", "bennu", "ceres"}) EXPECT_TRUE(has(msg, name)) << msg;
  j["gravity"] = -1.0;
  EXPECT_EQ(config_error([&] { read_impact_config(j, config_dir()); }), "gravity = -1.0: must be in (0, 1000) [m/s^2]");
}

TEST(ImpactConfigRules, UnknownTopLevelAndNestedKeys) {
  Json j = minimal();
  j["solvr"] = Json::object();
  std::string msg = config_error([&] { read_impact_config(j, config_dir()); });
  EXPECT_TRUE(has(msg, "solvr: unknown key; did you mean \"solver\"?")) << msg;
  j = minimal();
  j["solver"] = {{"integration", {{"segmnets", 10}}}};
  msg = config_error([&] { read_impact_config(j, config_dir()); });
  EXPECT_TRUE(has(msg, "solver.integration.segmnets: unknown key; did you mean \"segments\"?")) << msg;
}

TEST(ImpactConfigRules, SolverChoiceAndRanges) {
  Json j = minimal();
  j["solver"] = {{"method", "rk45"}};
  EXPECT_EQ(config_error([&] { read_impact_config(j, config_dir()); }),
            "solver.method = \"rk45\": unknown choice; valid: bdf, adams, fixed_rk4");
  j["solver"] = {{"rtol", 0.0}};
  EXPECT_EQ(config_error([&] { read_impact_config(j, config_dir()); }), "solver.rtol = 0.0: must be in (0, 0.1]");
  j["solver"] = {{"integration", {{"mode", "spline"}}}};
  EXPECT_EQ(config_error([&] { read_impact_config(j, config_dir()); }),
            "solver.integration.mode = \"spline\": unknown choice; valid: arc, polygon");
}

// lambda_speed: read, echoed by medium_to_json (absent when constant), its range checked by path.
TEST(ImpactConfigRules, SpeedDependentLambdaRoundTripsAndIsChecked) {
  Json med = Json::parse(std::ifstream(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json"));
  EXPECT_FALSE(medium_to_json(resolve_medium(med, "medium", config_dir())).contains("lambda_speed"));
  med["lambda_speed"] = {{"exponent", 0.3}, {"reference_froude", 5.5}};
  const Medium m = resolve_medium(med, "medium", config_dir());
  EXPECT_EQ(m.lambda_exponent, 0.3);
  EXPECT_EQ(m.lambda_reference_froude, 5.5);
  const Medium again = resolve_medium(medium_to_json(m), "medium", config_dir());
  EXPECT_EQ(again.lambda_exponent, 0.3);
  EXPECT_EQ(again.lambda_reference_froude, 5.5);
  Json j = minimal();
  j["medium"] = med;
  j["medium"]["lambda_speed"]["exponent"] = 1.5;
  std::string path;
  std::string msg = config_error([&] { read_impact_config(j, config_dir()); }, &path);
  EXPECT_EQ(path, "medium.lambda_speed.exponent") << msg;
  j["medium"]["lambda_speed"] = {{"reference_froude", 2.0}};
  msg = config_error([&] { read_impact_config(j, config_dir()); }, &path);
  EXPECT_EQ(path, "medium.lambda_speed.exponent") << msg;
  j["medium"]["lambda_speed"] = {{"exponent", 0.2}, {"reference", 2.0}};
  msg = config_error([&] { read_impact_config(j, config_dir()); }, &path);
  EXPECT_TRUE(has(msg, "medium.lambda_speed.reference: unknown key")) << msg;
}

TEST(ImpactConfigRules, MissingMediumFile) {
  Json j = minimal();
  j["medium"] = "no_such_medium.json";
  std::string path;
  const std::string msg = config_error([&] { read_impact_config(j, config_dir()); }, &path);
  EXPECT_EQ(path, "medium");
  EXPECT_TRUE(has(msg, "medium = \"no_such_medium.json\": medium file not found")) << msg;
}

TEST(ImpactConfigRules, MalformedMediumFile) {
  const std::string dir = scratch("malformed_medium");
  {
    std::ofstream(dir + "/broken.json") << "{ \"name\": \"x\", \"alpha\": { \"model\": \"fourier\" ";
  }
  Json j = minimal();
  j["medium"] = dir + "/broken.json";
  std::string msg = config_error([&] { read_impact_config(j, config_dir()); });
  EXPECT_TRUE(has(msg, dir + "/broken.json")) << msg;
  EXPECT_TRUE(has(msg, "JSON parse error")) << msg;
  // Valid JSON, invalid content: the file and the JSON path inside it are named.
  {
    std::ofstream(dir + "/bad_value.json")
        << R"({"name": "x", "alpha": {"model": "fourier", "zeta0_kgpm3": -5}, "bulk_density_kgpm3": 2000})";
  }
  j["medium"] = dir + "/bad_value.json";
  msg = config_error([&] { read_impact_config(j, config_dir()); });
  EXPECT_TRUE(has(msg, dir + "/bad_value.json")) << msg;
  EXPECT_TRUE(has(msg, "alpha.zeta0_kgpm3 = -5: must be > 0 [kg/m^3]")) << msg;
}

TEST(ImpactConfigRules, SpeedIsConvertedToFroude) {
  Json j = minimal();
  j["launch"] = {{"speed_mps", 7.0}, {"angle_deg", 45}};
  j["gravity"] = "moon";
  const ImpactSpec s = read_impact_config(j, config_dir());
  EXPECT_NEAR(s.launch.froude, 7.0 / std::sqrt(1.62 * s.projectile.radius_m), 1e-12);
}

// ---- apply_override ----------------------------------------------------------------

TEST(OverrideRules, ParsesJsonElseString) {
  Json j = minimal();
  apply_override(j, "launch.angle_deg=30");
  apply_override(j, "gravity=moon");
  apply_override(j, "solver.integration.mode=polygon");  // creates intermediate objects
  EXPECT_EQ(j["launch"]["angle_deg"], 30);
  EXPECT_EQ(j["gravity"], "moon");
  EXPECT_EQ(j["solver"]["integration"]["mode"], "polygon");
}

TEST(OverrideRules, BadSyntax) {
  Json j = minimal();
  for (const char* bad : {"launch.angle_deg", "=30"}) {
    const std::string msg = config_error([&] { apply_override(j, bad); });
    EXPECT_TRUE(has(msg, "expected KEY=VALUE")) << msg;
  }
  const std::string msg = config_error([&] { apply_override(j, "launch..angle_deg=3"); });
  EXPECT_TRUE(has(msg, "empty path segment")) << msg;
}

TEST(OverrideRules, NonObjectIntermediate) {
  Json j = minimal();
  std::string path;
  const std::string msg = config_error([&] { apply_override(j, "launch.froude.value=3"); }, &path);
  EXPECT_EQ(path, "launch.froude.value");
  EXPECT_TRUE(has(msg, "\"launch.froude\" is not an object, cannot set \"value\"")) << msg;
}

TEST(OverrideRules, UnknownFinalKeyRejectedByReader) {
  Json j = minimal();
  apply_override(j, "launch.angel_deg=30");
  const std::string msg = config_error([&] { read_impact_config(j, config_dir()); });
  EXPECT_TRUE(has(msg, "launch.angel_deg: unknown key; did you mean \"angle_deg\"?")) << msg;
}

}  // namespace
}  // namespace drft
