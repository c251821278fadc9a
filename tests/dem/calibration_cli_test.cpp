// End to end: `drft calibrate data/configs/calibrate_quick.json` (small bed, 3 x 3
// grid), --resume, the medium file through the solver (`drft run` echoes the
// loaded medium), and exit status 2 naming the JSON path for bad configs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dem/dem_cli_util.hpp"
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using drft_cli_test::cfg;
using drft_cli_test::CliRun;
using drft_cli_test::drft;

json read_json(const fs::path& p) { return json::parse(std::ifstream(p)); }

// The quick calibration, run once for the whole suite.
class CalibrationCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One directory per process: ctest runs each test of this suite as its own process, in parallel.
    work_ = fs::temp_directory_path() / ("drft_calibration_quick_" + std::to_string(::getpid()));
    fs::remove_all(work_);
    first_ = drft("calibrate " + cfg("calibrate_quick.json") + " --work " + work_.string() + " -o " +
                  (work_ / "quick_medium.json").string() + " -j 2 -q");
  }
  static fs::path work_;
  static CliRun first_;
};
fs::path CalibrationCli::work_;
CliRun CalibrationCli::first_;

TEST_F(CalibrationCli, QuickCalibrationGivesPositiveZetaWithUncertainty) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  for (const char* f : {"quick_medium.json", "medium.json", "calibration.json", "alpha_table.csv", "force_depth.png",
                        "alpha_fit.png", "bed_main.bed"}) {
    EXPECT_TRUE(fs::exists(work_ / f)) << f;
  }
  const json m = read_json(work_ / "quick_medium.json");
  const double zeta0 = m["alpha"]["zeta0_kgpm3"];
  const double se = m["provenance"]["zeta0_se_kgpm3"];
  EXPECT_TRUE(std::isfinite(zeta0));
  EXPECT_GT(zeta0, 0.0);
  EXPECT_TRUE(std::isfinite(se));
  EXPECT_GT(se, 0.0);
  EXPECT_LT(se, zeta0);
  EXPECT_EQ(m["alpha"]["model"], "fourier");
  EXPECT_GT(m["bulk_density_kgpm3"].get<double>(), 0.0);
  EXPECT_TRUE(m["provenance"].contains("projectile_mass_convention"));
  // A sphere-mass bed measures forces per monolayer of 2D spheres: the medium says so.
  EXPECT_EQ(m["projectile_convention"], "sphere_monolayer");
  EXPECT_EQ(m["provenance"]["projectile"]["mass_convention"], "sphere_monolayer");
  EXPECT_TRUE(m["provenance"].contains("metadata"));
  const json c = read_json(work_ / "calibration.json");
  EXPECT_EQ(c["runs"].size(), 9u + 2u);  // 3 x 3 grid + 2 lambda runs
  // A horizontal plate pushed down is lifted (design §1.2): alpha_z(0, 90 deg) > 0.
  EXPECT_GT(c["alpha_z_0_90_npm3"].get<double>(), 0.0);
  for (const auto& r : c["runs"]) {
    EXPECT_TRUE(r["fit_valid"].get<bool>()) << r["id"];
    EXPECT_GT(r["inertial_number_max"].get<double>(), 0.0) << r["id"];
  }
  EXPECT_EQ(c["fourier_generic"]["residual_z_kgpm3"].size(), 9u);
}

TEST_F(CalibrationCli, ResumeReusesEveryRunAndReproducesTheMedium) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const CliRun r = drft("calibrate " + cfg("calibrate_quick.json") + " --work " + work_.string() + " -o " +
                        (work_ / "resumed_medium.json").string() + " --resume -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const json c = read_json(work_ / "calibration.json");
  for (const auto& run : c["runs"]) EXPECT_TRUE(run["from_cache"].get<bool>()) << run["id"];
  const json a = read_json(work_ / "quick_medium.json"), b = read_json(work_ / "resumed_medium.json");
  EXPECT_EQ(a["alpha"], b["alpha"]);
  EXPECT_EQ(a["lambda"], b["lambda"]);
  EXPECT_EQ(a["bulk_density_kgpm3"], b["bulk_density_kgpm3"]);
}

// A shipped medium must be reproducible from its config alone: a second calibration from scratch
// (fresh work directory, new bed, every plate run recomputed) on one thread instead of two gives the same
// file except for the run's own record (versions, creation time, wall time).
TEST_F(CalibrationCli, FreshRunOnOneThreadReproducesTheMedium) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path work = work_.string() + "_fresh";
  fs::remove_all(work);
  const CliRun r = drft("calibrate " + cfg("calibrate_quick.json") + " --work " + work.string() + " -o " +
                        (work / "fresh_medium.json").string() + " -j 1 -q");
  ASSERT_EQ(r.status, 0) << r.err;
  json a = read_json(work_ / "quick_medium.json"), b = read_json(work / "fresh_medium.json");
  for (json* m : {&a, &b}) {
    ASSERT_TRUE((*m)["provenance"].contains("metadata"));
    (*m)["provenance"].erase("metadata");
    (*m)["provenance"].erase("wall_seconds");
  }
  EXPECT_EQ(a, b);
  fs::remove_all(work);
}

TEST_F(CalibrationCli, MediumLoadsInTheSolverAndRoundTrips) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path medium = work_ / "quick_medium.json";
  const fs::path out = work_ / "run";
  const CliRun r = drft("run " + cfg("paper_example.json") + " -o " + out.string() + " --set medium=" +
                        medium.string() + " --set launch.froude=5 -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = read_json(out / "summary.json");
  // Find the echoed medium (the solver's medium_to_json of what it loaded).
  const json* echoed = nullptr;
  if (s.contains("config") && s["config"].contains("medium")) echoed = &s["config"]["medium"];
  else if (s.contains("medium")) echoed = &s["medium"];
  ASSERT_NE(echoed, nullptr) << "summary.json has no medium";
  const json file = read_json(medium);
  EXPECT_EQ((*echoed)["alpha"], file["alpha"]);
  EXPECT_EQ((*echoed)["lambda"], file["lambda"]);
  EXPECT_EQ((*echoed)["bulk_density_kgpm3"], file["bulk_density_kgpm3"]);
  EXPECT_EQ((*echoed)["provenance"], file["provenance"]);
  EXPECT_EQ((*echoed)["projectile_convention"], file["projectile_convention"]);
}

// The trap: the usual projectile (density_kgpm3, R = 8.08 mm) with the calibrated medium. Its
// mass is the sphere mass 4/3 pi R^3 rho_p (the medium's convention), not the disc mass per metre
// pi R^2 rho_p that sank 146 R; and a bare mass is refused with the key to set.
TEST_F(CalibrationCli, CalibratedMediumGetsTheSphereMassOrStops) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path medium = work_ / "quick_medium.json";
  const fs::path out = work_ / "run_trap";
  const CliRun r = drft("run " + cfg("paper_example.json") + " -o " + out.string() + " --set medium=" + medium.string() + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = read_json(out / "summary.json");
  const double R = 0.00808, rho = 2500.0, pi = 3.14159265358979323846;
  EXPECT_NEAR(s["config"]["projectile"]["mass_per_length_kgpm"].get<double>(), 4.0 / 3.0 * pi * R * R * R * rho,
              1e-12 * 4.0 / 3.0 * pi * R * R * R * rho);
  EXPECT_EQ(s["config"]["projectile"]["mass_convention"], "sphere_monolayer");
  const CliRun bare = drft("run " + cfg("paper_example.json") + " -o " + (work_ / "run_bare").string() +
                           " --set medium=" + medium.string() +
                           " --set 'projectile={\"radius_m\":0.00808,\"mass_per_length_kgpm\":0.5128}' -q");
  EXPECT_EQ(bare.status, 2);
  EXPECT_NE(bare.err.find("set projectile.mass_convention"), std::string::npos) << bare.err;
}

// The shipped medium must be the product of the shipped config (tools/check_calibration.sh re-makes it
// in full; this cheap check catches a config edited without re-making the medium): every setting the
// config gives is the one recorded in the medium's provenance, and the medium loads in the solver.
// A shipped medium records the settings of the config it is made from, and loads in `drft run`.
void expect_shipped(const std::string& config_name, const std::string& medium_name) {
  const std::string src = DRFT_SOURCE_DIR;
  const json config = read_json(src + "/data/configs/" + config_name);
  const json medium = read_json(src + "/data/media/" + medium_name);
  const json& prov = medium.at("provenance");
  EXPECT_EQ(prov.at("calibration_name"), config.at("name"));
  for (const auto& [key, value] : config.at("plate").items()) {
    EXPECT_EQ(prov.at("plate").at(key).get<double>(), value.get<double>()) << "plate." << key;
  }
  for (const char* axis : {"beta_deg", "gamma_deg"}) {
    EXPECT_EQ(prov.at("grid").at(axis).get<std::vector<double>>(), config.at("grid").at(axis).get<std::vector<double>>())
        << axis;
  }
  const json& bed = prov.at("bed").at("config");
  for (const auto& [key, value] : config.at("bed").at("grains").items()) {
    if (value.is_number()) {
      EXPECT_EQ(bed.at("grains").at(key).get<double>(), value.get<double>()) << key;
    }
  }
  EXPECT_EQ(bed.at("seed"), config.at("bed").at("seed"));
  EXPECT_EQ(bed.at("box").at("width_m").get<double>(), config.at("bed").at("box").at("width_m").get<double>());
  for (const auto& [key, value] : config.at("bed").at("contact").items()) {
    EXPECT_EQ(prov.at("contact").at(key), value.is_number() ? json(value.get<double>()) : value) << key;
  }
  EXPECT_NE(prov.at("metadata").at("git_hash"), "unknown");

  const fs::path out = fs::temp_directory_path() / ("drft_shipped_medium_" + std::to_string(::getpid()));
  const CliRun r = drft("run " + cfg("paper_example.json") + " -o " + out.string() +
                        " --set medium=" + src + "/data/media/" + medium_name + " --set launch.froude=5 -q");
  EXPECT_EQ(r.status, 0) << r.err;
  fs::remove_all(out);
}

TEST(ShippedCalibration, MediumRecordsTheShippedConfigAndLoads) {
  expect_shipped("calibrate_sphere.json", "dem2d_sphere.json");
}

// The slab-convention medium of the DEM maps: three beds, as its config says; per-metre projectile.
TEST(ShippedCalibration, SlabMediumRecordsItsConfigAndItsBeds) {
  expect_shipped("calibrate_paper.json", "dem2d_paper.json");
  const std::string src = DRFT_SOURCE_DIR;
  const json config = read_json(src + "/data/configs/calibrate_paper.json");
  const json medium = read_json(src + "/data/media/dem2d_paper.json");
  EXPECT_EQ(medium.at("projectile_convention"), "per_metre");
  const json& beds = medium.at("provenance").at("replicas").at("beds");
  ASSERT_EQ(beds.size(), 1 + config.at("replicas").at("seeds").size());
  for (std::size_t k = 1; k < beds.size(); ++k) EXPECT_EQ(beds[k].at("seed"), config.at("replicas").at("seeds")[k - 1]);
  const json speed = read_json(src + "/data/media/dem2d_paper_lambda_speed.json");
  EXPECT_EQ(speed.at("alpha"), medium.at("alpha"));  // the same runs; only lambda differs
  EXPECT_GT(speed.at("lambda_speed").at("exponent").get<double>(), 0.0);
}

// Two independently settled beds (seeds 3 and 4): every grid point of the table is the mean of
// the two beds' measured alpha0 (read back from the runs in calibration.json), and, least squares
// being linear in the data, the generic fit of the mean table equals the mean of the per-bed fits.
TEST(CalibrationReplicas, TableIsTheMeanOverTheBeds) {
  const fs::path work = fs::temp_directory_path() / ("drft_calibration_replicas_" + std::to_string(::getpid()));
  fs::remove_all(work);
  const CliRun r = drft("calibrate " + cfg("calibrate_quick.json") + " --work " + work.string() +
                        " -j 2 -q --set 'replicas={\"seeds\":[4]}'");
  ASSERT_EQ(r.status, 0) << r.err;
  const json cal = read_json(work / "calibration.json");
  ASSERT_EQ(cal["runs"].size(), 2u * (9 + 2));  // 3 x 3 grid and 2 lambda runs per bed
  std::map<std::string, std::vector<double>> z;  // "beta,gamma" -> alpha0_z per bed
  for (const auto& run : cal["runs"]) {
    if (run["group"] != "grid") continue;
    EXPECT_EQ(run["bed"] == "replica", run.contains("replica_seed"));
    z[run["beta_deg"].dump() + "," + run["gamma_deg"].dump()].push_back(run["alpha0_z_kgpm3"].get<double>());
  }
  std::ifstream table(work / "alpha_table.csv");
  std::string line;
  std::getline(table, line);
  int points = 0;
  while (std::getline(table, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    const auto& v = z.at(json(std::stod(f[0])).dump() + "," + json(std::stod(f[1])).dump());
    ASSERT_EQ(v.size(), 2u);
    EXPECT_NEAR(std::stod(f[3]), 0.5 * (v[0] + v[1]), 1e-6 * (std::fabs(v[0]) + std::fabs(v[1])) + 1e-9) << line;
    ++points;
  }
  EXPECT_EQ(points, 9);
  const json& rep = cal["replicas"];
  ASSERT_EQ(rep["beds"].size(), 2u);
  EXPECT_EQ(rep["beds"][1]["seed"], 4);
  const double z0 = rep["beds"][0]["zeta0_kgpm3"], z1 = rep["beds"][1]["zeta0_kgpm3"];
  const json m = read_json(work / "medium.json");
  EXPECT_NEAR(m["alpha"]["zeta0_kgpm3"].get<double>(), 0.5 * (z0 + z1), 1e-9 * std::fabs(z0 + z1));
  EXPECT_GE(m["provenance"]["zeta0_se_kgpm3"].get<double>(), rep["zeta0_kgpm3"]["se_spread"].get<double>());
  EXPECT_EQ(m["provenance"]["replicas"]["beds"].size(), 2u);
  fs::remove_all(work);
}

TEST(CalibrationConfig, BadValuesExitTwoNamingTheJsonPath) {
  const fs::path work = fs::temp_directory_path() / ("drft_calibration_bad_" + std::to_string(::getpid()));
  const std::string base = "calibrate " + cfg("calibrate_quick.json") + " --work " + work.string() + " -q ";
  const std::pair<std::string, std::string> cases[] = {
      {"--set plate.speed_mps=-1", "plate.speed_mps"},
      {"--set grid.beta_deg=[0,0]", "grid.beta_deg[1]"},
      {"--set grid.gamma_deg=[0,120]", "grid.gamma_deg[1]"},
      {"--set bed.grains.count=0", "bed.grains.count"},
      {"--set plate.speeed=1", "plate.speeed"},
      {"--set 'checks.gravity={\"points_deg\":[[0]]}'", "checks.gravity.points_deg[0]"},
      {"--set lambda.froude=[]", "lambda.froude"},
      {"--set plate.horizontal_skip_m=1", "plate.horizontal_skip_m"},
      {"--set 'replicas={\"seeds\":[3]}'", "replicas.seeds[0] = 3: each bed needs its own seed (bed.seed is 3)"},
      {"--set 'replicas={\"seeds\":[]}'", "replicas.seeds: must be a non-empty array"},
      {"--set 'replicas={\"seeds\":[4,4]}'", "replicas.seeds[1]"},
      {"--set 'replicas={\"seeds\":[2.5]}'", "replicas.seeds[0]"},
  };
  for (const auto& c : cases) {
    const CliRun r = drft(base + c.first);
    EXPECT_EQ(r.status, 2) << c.first << ": " << r.err;
    EXPECT_NE(r.err.find(c.second), std::string::npos) << c.first << ": " << r.err;
  }
}

}  // namespace
