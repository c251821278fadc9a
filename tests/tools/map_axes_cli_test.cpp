// drft map over generic axes (map.axes): the classic Fr x angle map reproduced through the keys,
// a medium.lambda axis against drft run of every cell, the units of the labels, the errors; and a
// speed-axis map labelled in speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "drft/campaign/map_axes.hpp"
#include "map_cli_util.hpp"

namespace drft {
namespace {

using test::run_drft;
using test::slurp;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k) {
      if (header[k] == name) return k;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream ls(line);
  for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

Csv read_csv(const std::string& path) {
  Csv c;
  std::istringstream in(slurp(path));
  std::string line;
  std::getline(in, line);
  c.header = fields(line);
  while (std::getline(in, line)) c.rows.push_back(fields(line));
  return c;
}

nlohmann::json axis(const std::string& key, double min, double max, int count) {
  return {{"key", key}, {"min", min}, {"max", max}, {"count", count}};
}

// The classic config with its two axes given as map.axes instead.
nlohmann::json as_generic(nlohmann::json config) {
  const nlohmann::json fr = config["map"]["froude"], an = config["map"]["angle_deg"];
  config["map"].erase("froude");
  config["map"].erase("angle_deg");
  config["map"]["axes"] = {axis("launch.froude", fr["min"], fr["max"], fr["count"]),
                           axis("launch.angle_deg", an["min"], an["max"], an["count"])};
  return config;
}

TEST(MapAxesCli, FroudeAndAngleKeysReproduceTheClassicMapBitForBit) {
  const std::string dir = test::scratch_dir("axes_classic");
  const nlohmann::json classic = test::small_map_config(9, 7);
  const std::string a = dir + "/classic.json", b = dir + "/generic.json";
  std::ofstream(a) << classic.dump(2);
  std::ofstream(b) << as_generic(classic).dump(2);
  for (const char* mode : {"full", "adaptive"}) {
    const std::string set = std::string(" --no-pictures -q --threads 2 --set map.refine.coarse_step=2 --set map.refine.mode=") + mode;
    const auto rc = run_drft("map " + a + " -o " + dir + "/c_" + mode + set, dir);
    const auto rg = run_drft("map " + b + " -o " + dir + "/g_" + mode + set, dir);
    ASSERT_EQ(rc.code, 0) << rc.err;
    ASSERT_EQ(rg.code, 0) << rg.err;
    const Csv c = read_csv(dir + "/c_" + mode + "/map.csv"), g = read_csv(dir + "/g_" + mode + "/map.csv");
    ASSERT_EQ(c.rows.size(), 2u * 9u * 7u);
    ASSERT_EQ(g.rows.size(), c.rows.size());
    ASSERT_EQ(g.header.size(), c.header.size() + 2);
    const std::size_t fx = g.col("launch.froude"), fy = g.col("launch.angle_deg");
    for (std::size_t k = 0; k < c.rows.size(); ++k) {
      for (const char* name : {"gravity_mps2", "froude", "angle_deg", "speed_mps", "outcome", "max_depth_over_radius",
                               "end_time_scaled", "steps", "status", "exit_froude", "final_depth_over_radius"}) {
        EXPECT_EQ(g.rows[k][g.col(name)], c.rows[k][c.col(name)]) << mode << " row " << k << " " << name;
      }
      EXPECT_EQ(g.rows[k][fx], c.rows[k][c.col("froude")]) << k;
      EXPECT_EQ(g.rows[k][fy], c.rows[k][c.col("angle_deg")]) << k;
    }
    const auto jc = nlohmann::json::parse(slurp(dir + "/c_" + mode + "/map.json"));
    const auto jg = nlohmann::json::parse(slurp(dir + "/g_" + mode + "/map.json"));
    EXPECT_EQ(jg["gravities"][1]["counts"], jc["gravities"][1]["counts"]) << mode;
    EXPECT_EQ(jg["cross_gravity_agreement"]["all"], jc["cross_gravity_agreement"]["all"]) << mode;
  }
}

// The generic medium inline, so that drft run --set medium.lambda=... works on the same base config.
nlohmann::json lambda_config() {
  nlohmann::json c = test::small_map_config(2, 2);
  c["gravity"] = "earth";
  c["medium"] = nlohmann::json::parse(slurp(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json"));
  c["launch"] = {{"froude", 12}, {"angle_deg", 30}};
  c["map"] = {{"axes", {axis("medium.lambda", 0, 3, 7), axis("launch.froude", 8, 16, 2)}}};
  return c;
}

TEST(MapAxesCli, LambdaAxisMakesShallowerImpactsAndEveryCellIsItsOwnRun) {
  const std::string dir = test::scratch_dir("axes_lambda");
  const std::string cfg = test::write_config(dir, lambda_config());
  const auto r = run_drft("map " + cfg + " -o " + dir + "/out --threads 2", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 launch.froude x 7 medium.lambda"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no explorer page"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/map.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/map.svg"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/map.html"));
  const Csv csv = read_csv(dir + "/out/map.csv");
  ASSERT_EQ(csv.rows.size(), 14u);
  const std::size_t cl = csv.col("medium.lambda"), cf = csv.col("launch.froude"), cd = csv.col("max_depth_over_radius");
  for (std::size_t row = 0; row < 2; ++row) {
    for (std::size_t k = 1; k < 7; ++k) {  // more inertial drag, shallower
      const auto& lo = csv.rows[row * 7 + k - 1];
      const auto& hi = csv.rows[row * 7 + k];
      ASSERT_GT(std::stod(hi[cl]), std::stod(lo[cl]));  // lambda grows along the row
      EXPECT_LT(std::stod(hi[cd]), std::stod(lo[cd])) << "Fr " << hi[cf] << ", lambda " << hi[cl];
    }
  }
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    const auto& c = csv.rows[k];
    EXPECT_EQ(c[csv.col("froude")], c[cf]);  // the cell's own launch in the base columns
    EXPECT_EQ(c[csv.col("angle_deg")], "30");
    const std::string out = dir + "/run" + std::to_string(k);
    const auto run = run_drft("run " + cfg + " -o " + out + " -q --unset map --set output.trajectory=false --set medium.lambda=" +
                                  c[cl] + " --set launch.froude=" + c[cf], dir);
    ASSERT_EQ(run.code, 0) << run.err;
    const auto s = nlohmann::json::parse(slurp(out + "/summary.json"));
    char depth[32];
    std::snprintf(depth, sizeof depth, "%.8g", s["max_depth_over_radius"].get<double>());
    EXPECT_EQ(c[csv.col("outcome")], s["outcome"].get<std::string>()) << k;
    EXPECT_EQ(c[cd], depth) << k;
    EXPECT_EQ(std::stol(c[csv.col("steps")]), s["solver_stats"]["steps"].get<long>()) << k;
  }
  const auto j = nlohmann::json::parse(slurp(dir + "/out/map.json"));
  ASSERT_EQ(j["grid"]["axes"].size(), 2u);
  EXPECT_EQ(j["grid"]["axes"][0]["key"], "medium.lambda");
  EXPECT_EQ(j["grid"]["axes"][0]["unit"], "");
  EXPECT_EQ(j["grid"]["axes"][1]["unit"], "-");
  EXPECT_FALSE(j["grid"].contains("froude"));
  EXPECT_FALSE(j["gravities"][0].contains("centroids"));
  EXPECT_TRUE(j["gravities"][0].contains("note"));
  const auto report = run_drft("report " + dir + "/out", dir);
  EXPECT_EQ(report.code, 2);
  EXPECT_NE(report.err.find("generic axes"), std::string::npos) << report.err;
}

TEST(MapAxesCli, AxisLabelsCarryTheKeyAndItsUnit) {
  EXPECT_EQ(key_label("projectile.radius_m"), "projectile.radius_m  [m]");
  EXPECT_EQ(key_label("launch.angle_deg"), "launch.angle_deg  [deg]");
  EXPECT_EQ(key_label("launch.speed_mps"), "launch.speed_mps  [m/s]");
  EXPECT_EQ(key_label("projectile.density_kgpm3"), "projectile.density_kgpm3  [kg/m^3]");
  EXPECT_EQ(key_label("launch.froude"), "launch.froude  [-]");
  EXPECT_EQ(key_label("medium.lambda"), "medium.lambda");
  EXPECT_EQ(key_unit("launch.spin_radps"), "rad/s");

  const std::string dir = test::scratch_dir("axes_radius");
  nlohmann::json c = test::small_map_config(2, 2);
  c["launch"] = {{"froude", 12}, {"angle_deg", 30}};
  c["map"] = {{"axes", {axis("projectile.radius_m", 0.004, 0.012, 3), axis("launch.angle_deg", 20, 60, 3)}}};
  const auto r = run_drft("map " + test::write_config(dir, c) + " -o " + dir + "/out -q --no-html", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/out/map.json"));
  EXPECT_EQ(j["grid"]["axes"][0]["unit"], "m");
  EXPECT_EQ(j["grid"]["axes"][1]["unit"], "deg");
  const Csv csv = read_csv(dir + "/out/map.csv");
  ASSERT_EQ(csv.rows.size(), 2u * 9u);
  // speed_mps from each cell's own radius: sqrt(R) at fixed Fr and g.
  const double v0 = std::stod(csv.rows[0][csv.col("speed_mps")]), v2 = std::stod(csv.rows[2][csv.col("speed_mps")]);
  EXPECT_NEAR(v2 / v0, std::sqrt(3.0), 1e-6);
}

TEST(MapAxesCli, BadAxesFailBeforeAnyCaseNamingThePath) {
  const std::string dir = test::scratch_dir("axes_bad");
  nlohmann::json base = lambda_config();
  struct Case {
    nlohmann::json axes;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{axis("medium.lamda", 0, 1, 2), axis("launch.froude", 8, 16, 2)}, "medium.lamda"},
      {{axis("launch.froud", 1, 2, 2), axis("launch.angle_deg", 20, 30, 2)}, "launch.froud"},
      {{axis("projectile.radius_m", -1, 0.01, 2), axis("launch.angle_deg", 20, 30, 2)}, "projectile.radius_m = -1"},
      {{axis("launch.angle_deg", 20, 95, 2), axis("launch.froude", 8, 16, 2)}, "launch.angle_deg = 95"},
      {{axis("launch.froude", 8, 16, 2), axis("launch.froude", 8, 16, 2)}, "map.axes[1].key"},
      {{axis("map.refine.coarse_step", 2, 4, 2), axis("launch.froude", 8, 16, 2)}, "map.axes[0].key"},
      {{axis("gravity", 2, 4, 2), axis("launch.froude", 8, 16, 2)}, "map.axes[0].key"},
      {{axis("launch.froude", 8, 16, 2)}, "map.axes = "},
      {{{{"key", "launch.froude"}, {"min", 8}, {"max", 16}}, axis("medium.lambda", 0, 1, 2)}, "map.axes[0].count"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    nlohmann::json c = base;
    c["map"]["axes"] = cases[k].axes;
    const std::string sub = dir + "/c" + std::to_string(k);
    std::filesystem::create_directories(sub);
    const auto r = run_drft("map " + test::write_config(sub, c) + " -o " + sub + "/out -q", sub);
    EXPECT_EQ(r.code, 2) << cases[k].axes.dump() << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(cases[k].expect), std::string::npos) << cases[k].axes.dump() << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(sub + "/out")) << cases[k].axes.dump();
  }
  nlohmann::json both = base;
  both["map"]["froude"] = {{"min", 1}, {"max", 2}, {"count", 2}};
  const auto r = run_drft("map " + test::write_config(dir, both) + " -o " + dir + "/out -q", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("map.froude"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
}

TEST(MapAxesCli, SpeedAxisMapIsLabelledInSpeed) {
  const std::string dir = test::scratch_dir("axes_speed");
  nlohmann::json speed = test::small_map_config(5, 3);
  speed["map"].erase("froude");
  speed["map"]["speed_mps"] = {{"min", 1}, {"max", 7}, {"count", 5}};
  const auto r = run_drft("map " + test::write_config(dir, speed) + " -o " + dir + "/speed --no-html", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("3 angles x 5 speeds x 2 gravities"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("launch speeds 1 .. 7 m/s at g = 9.81 m/s^2"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(" Fr x "), std::string::npos) << r.out;
  // The same cells given as Fr: the outcomes agree, the pictures differ only by their x axis.
  const auto j = nlohmann::json::parse(slurp(dir + "/speed/map.json"));
  nlohmann::json fr = test::small_map_config(5, 3);
  fr["map"]["froude"] = {{"min", j["grid"]["froude"]["min"]}, {"max", j["grid"]["froude"]["max"]}, {"count", 5}};
  std::filesystem::create_directories(dir + "/fr");
  const auto rf = run_drft("map " + test::write_config(dir + "/fr", fr) + " -o " + dir + "/fr/out -q --no-html", dir);
  ASSERT_EQ(rf.code, 0) << rf.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir + "/fr/out/map.json"))["gravities"][0]["counts"], j["gravities"][0]["counts"]);
  EXPECT_NE(slurp(dir + "/fr/out/map.png"), slurp(dir + "/speed/map.png"));
}

}  // namespace
}  // namespace drft
