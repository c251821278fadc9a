// `drft dem map --export-lammps` and `drft dem classify-lammps` on a map export, end to end on the
// tiny bed of tests/data/dem_map: the decks share one data file per gravity, LAMMPS (when `lmp` is
// installed; skipped with a message otherwise) runs them, and the map written from the LAMMPS runs
// agrees case by case with the single-deck classification of the same runs (a second code path);
// a case whose run is missing fails alone; options without a LAMMPS equivalent are refused.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "map_cli_util.hpp"

namespace drft {
namespace {

namespace fs = std::filesystem;

bool have_lammps() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

// Earth only, one angle, two Fr, one position: two decks on the 250-grain bed.
std::string tiny_export_config(const std::string& dir, const nlohmann::json& changes = nlohmann::json::object()) {
  nlohmann::json c = {{"gravity", {"earth"}},
                      {"map", {{"angle_deg", {{"min", 45}, {"max", 45}, {"count", 1}}}, {"positions", {{"count", 1}}}}},
                      {"freeze", {{"enabled", false}}},
                      {"output", {{"collapse_cases", nlohmann::json::array()}}}};
  c.merge_patch(changes);
  return test::tiny_dem_map_config(dir, c);
}


std::vector<fs::path> deck_dirs(const std::string& root) {
  std::vector<fs::path> decks;
  for (const auto& e : fs::recursive_directory_iterator(root + "/cases")) {
    if (e.path().filename() == "in.lammps") decks.push_back(e.path().parent_path());
  }
  std::sort(decks.begin(), decks.end());
  return decks;
}

TEST(DemMapLammps, ExportWritesOneDeckPerCaseOnOneSharedDataFile) {
  const std::string dir = test::scratch_dir("dem_map_lammps_export");
  const auto r = test::run_drft("dem map " + tiny_export_config(dir) + " -o " + dir + "/lmp --export-lammps", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 decks"), std::string::npos) << r.out;
  const std::vector<fs::path> decks = deck_dirs(dir + "/lmp");
  ASSERT_EQ(decks.size(), 2u);
  ASSERT_TRUE(fs::exists(dir + "/lmp/beds/earth.lammps.data"));
  EXPECT_TRUE(fs::exists(dir + "/lmp/run_all.sh"));
  const auto m = nlohmann::json::parse(test::slurp(dir + "/lmp/lammps_map.json"));
  EXPECT_EQ(m["format"], "drft-lammps-map 1");
  EXPECT_EQ(m["decks"], 2);
  for (const fs::path& d : decks) {
    EXPECT_FALSE(fs::exists(d / "bed.data")) << d;     // the shared file, not a copy per case
    EXPECT_FALSE(fs::exists(d / "run_all.sh")) << d;   // one run_all.sh at the top
    const std::string script = test::slurp((d / "in.lammps").string());
    EXPECT_NE(script.find("read_data ../../../beds/earth.lammps.data"), std::string::npos) << script.substr(0, 600);
    const auto manifest = nlohmann::json::parse(test::slurp((d / "lammps_export.json").string()));
    EXPECT_EQ(manifest["config"]["case"]["angle_deg"], 45.0);
  }
  // The two decks launch at different Fr: their launch speeds differ by the ratio of the Froude numbers.
  const auto a = nlohmann::json::parse(test::slurp((decks[0] / "lammps_export.json").string()));
  const auto b = nlohmann::json::parse(test::slurp((decks[1] / "lammps_export.json").string()));
  EXPECT_NEAR(b["launch"]["speed_mps"].get<double>() / a["launch"]["speed_mps"].get<double>(),
              b["launch"]["froude"].get<double>() / a["launch"]["froude"].get<double>(), 1e-12);
}

TEST(DemMapLammps, FrozenGrainsAreRefusedBeforeAnythingIsWritten) {
  const std::string dir = test::scratch_dir("dem_map_lammps_freeze");
  const auto r = test::run_drft(
      "dem map " + tiny_export_config(dir, {{"freeze", {{"enabled", true}}}}) + " -o " + dir + "/lmp --export-lammps",
      dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("freeze.enabled"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/lmp/lammps_map.json"));
}

TEST(DemMapLammps, LammpsOptionsNeedExport) {
  const std::string dir = test::scratch_dir("dem_map_lammps_needs");
  const auto r = test::run_drft("dem map " + tiny_export_config(dir) + " -o " + dir + "/x --lammps-release 2026", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--export-lammps"), std::string::npos) << r.err;
}

TEST(DemMapLammps, ACaseWithoutItsLammpsRunFailsAloneAndTheMapIsWritten) {
  const std::string dir = test::scratch_dir("dem_map_lammps_missing");
  ASSERT_EQ(test::run_drft("dem map " + tiny_export_config(dir) + " -o " + dir + "/lmp --export-lammps -q", dir).code, 0);
  const auto r = test::run_drft("dem classify-lammps " + dir + "/lmp -q", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = test::csv_rows(test::slurp(dir + "/lmp/map.csv"));
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    EXPECT_EQ(row[8].rfind("failed: ", 0), 0u) << row[8];
    EXPECT_NE(row[8].find("projectile.dump"), std::string::npos) << row[8];  // names the missing file
  }
  const auto j = nlohmann::json::parse(test::slurp(dir + "/lmp/map.json"));
  EXPECT_EQ(j["counts"]["failed"], 2);
}

TEST(DemMapLammps, LammpsRunsJudgedAsAMapAgreeWithTheSingleDeckClassification) {
  if (!have_lammps()) GTEST_SKIP() << "lmp not found: install the Debian lammps package (tools/install-deps.sh)";
  const std::string dir = test::scratch_dir("dem_map_lammps_run");
  ASSERT_EQ(test::run_drft("dem map " + tiny_export_config(dir) + " -o " + dir + "/lmp --export-lammps -q --duration-s 0.3",
                           dir).code, 0);
  ASSERT_EQ(std::system(("NP=1 " + dir + "/lmp/run_all.sh > " + dir + "/run_all.out 2>&1").c_str()), 0)
      << "LAMMPS failed, see " << dir << "/run_all.out";
  const auto r = test::run_drft("dem classify-lammps " + dir + "/lmp", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"map.csv", "map.json", "map.png", "map.svg"}) EXPECT_TRUE(fs::exists(dir + "/lmp/" + f)) << f;
  const std::string text = test::slurp(dir + "/lmp/map.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "gravity_mps2,froude,angle_deg,speed_mps,outcome,max_depth_over_radius,end_time_scaled,steps,status,"
            "position,launch_x_m,exit_froude,exit_angle_deg,final_depth_over_radius,travel_over_radius");
  const auto rows = test::csv_rows(text);
  const std::vector<fs::path> decks = deck_dirs(dir + "/lmp");
  ASSERT_EQ(rows.size(), decks.size());
  for (std::size_t k = 0; k < decks.size(); ++k) {
    const std::string single = dir + "/single" + std::to_string(k);
    ASSERT_EQ(test::run_drft("dem classify-lammps " + decks[k].string() + " -o " + single + " -q", dir).code, 0);
    const auto s = nlohmann::json::parse(test::slurp(single + "/summary.json"));
    const auto& row = rows[k];
    EXPECT_EQ(row[8], "ok") << row[8];
    EXPECT_EQ(row[4], s["outcome"].get<std::string>()) << decks[k];
    EXPECT_NEAR(std::stod(row[5]), s["max_depth_over_radius"].get<double>(),
                1e-8 * std::max(1.0, s["max_depth_over_radius"].get<double>()));
    EXPECT_EQ(test::slurp(single + "/trajectory.csv"),
              test::slurp(dir + "/lmp/cases/" + fs::relative(decks[k], dir + "/lmp/cases").string() + "/trajectory.csv"));
  }
  const auto j = nlohmann::json::parse(test::slurp(dir + "/lmp/map.json"));
  EXPECT_EQ(j["counts"]["cases"], 2);
}

}  // namespace
}  // namespace drft
