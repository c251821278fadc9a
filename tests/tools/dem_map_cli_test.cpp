// drft dem map end to end on a tiny bed (tests/data/dem_map): outputs, thread-count invariance,
// resume after a real kill -9, and bad configs.
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "map_cli_util.hpp"
#include "subprocess_util.hpp"

namespace drft {
namespace {

std::string tiny_config(const std::string& dir, const nlohmann::json& changes = nlohmann::json::object()) {
  return test::tiny_dem_map_config(dir, changes);
}


TEST(DemMap, TinyMapWritesEveryOutputWithTheContractColumns) {
  const std::string dir = test::scratch_dir("dem_map_outputs");
  const auto r = test::run_drft("dem map " + tiny_config(dir) + " -o " + dir + "/out --threads 2 -q", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"map.csv", "map.json", "map.png", "map.svg", "collapse.png", "beds/base.bed", "beds/moon.bed"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + f)) << f;
  }
  const std::string text = test::slurp(dir + "/out/map.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "gravity_mps2,froude,angle_deg,speed_mps,outcome,max_depth_over_radius,end_time_scaled,steps,status,"
            "position,launch_x_m,exit_froude,exit_angle_deg,final_depth_over_radius,travel_over_radius");
  const auto rows = test::csv_rows(text);
  ASSERT_EQ(rows.size(), 16u);  // 2 gravities x 2 angles x 2 Fr x 2 positions
  for (const auto& row : rows) {
    ASSERT_GE(row.size(), 11u);
    const std::string o = row[4];
    EXPECT_TRUE(o == "ricochet" || o == "roll_out" || o == "full_stop" || o == "unresolved") << o;
  }
  // The positions are 4 mean grain diameters apart; the Moon runs the Earth's Fr at sqrt(g) scaled speeds.
  EXPECT_NEAR(std::stod(rows[1][10]) - std::stod(rows[0][10]), 4 * 2.4e-3, 0.1 * 2.4e-3);
  EXPECT_NEAR(std::stod(rows[8][3]) / std::stod(rows[0][3]), std::sqrt(1.62 / 9.81), 1e-6);
  const auto j = nlohmann::json::parse(test::slurp(dir + "/out/map.json"));
  for (const auto& g : j["gravities"]) {
    double sum = 0.0;
    for (const auto& kv : g["area_fractions"].items()) sum += kv.value().get<double>();
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  EXPECT_EQ(j["counts"]["cases"], 16);
  ASSERT_EQ(j["trajectory_collapse"].size(), 1u);  // Earth vs Moon
  EXPECT_EQ(j["trajectory_collapse"][0]["cases"], 8);
  EXPECT_EQ(j["position_agreement"].size(), 2u);
  // Cost: every case has a thread CPU time; integrated grain-steps never exceed steps x grains.
  for (const auto& c : j["cost"]) {
    EXPECT_EQ(c["cases"], 8);
    EXPECT_GT(c["cpu_seconds"].get<double>(), 0.0);
    const double f = c["integrated_fraction"].get<double>();
    EXPECT_GT(f, 0.0);
    EXPECT_LE(f, 1.0 + 1e-12);
    EXPECT_NEAR(c["integrated_particle_steps_per_cpu_second"].get<double>(),
                f * c["effective_particle_steps_per_cpu_second"].get<double>(),
                1e-9 * c["effective_particle_steps_per_cpu_second"].get<double>());
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/cases/moon/a60.00_fr12.000_p1/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/cases/earth/a25.00_fr03.000_p0/trajectory.csv"));
}

TEST(DemMap, OneThreadAndTwoThreadsGiveTheSameMap) {
  const std::string dir = test::scratch_dir("dem_map_threads");
  const std::string cfg = tiny_config(dir);
  ASSERT_EQ(test::run_drft("dem map " + cfg + " -o " + dir + "/one --threads 1 -q --no-pictures", dir).code, 0);
  ASSERT_EQ(test::run_drft("dem map " + cfg + " -o " + dir + "/two --threads 2 -q --no-pictures", dir).code, 0);
  EXPECT_EQ(test::slurp(dir + "/one/map.csv"), test::slurp(dir + "/two/map.csv"));
  EXPECT_EQ(test::slurp(dir + "/one/cases/moon/a25.00_fr12.000_p0/trajectory.csv"),
            test::slurp(dir + "/two/cases/moon/a25.00_fr12.000_p0/trajectory.csv"));
}

TEST(DemMap, KilledRunFinishesWithResumeAndMatchesACleanRun) {
  const std::string dir = test::scratch_dir("dem_map_resume");
  const std::string cfg = tiny_config(dir);
  ASSERT_EQ(test::run_drft("dem map " + cfg + " -o " + dir + "/clean --threads 2 -q", dir).code, 0);
  const std::string out = dir + "/killed";
  const pid_t pid = test::spawn_drft({"dem", "map", cfg, "-o", out, "--threads", "2", "-q", "--set",
                                      "map.debug.delay_ms=300"},
                                     {"/dev/null", dir + "/killed.log", ""});
  ASSERT_GT(pid, 0);
  const std::string checkpoint = out + "/map.checkpoint";
  test::wait_until([&] { return test::checkpoint_rows(checkpoint) >= 4; }, 120);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  ASSERT_EQ(test::wait_child(pid, 60).signal, SIGKILL) << "the map finished before it was killed";
  const std::size_t before = test::checkpoint_rows(checkpoint);
  EXPECT_LT(before, 16u);
  EXPECT_FALSE(std::filesystem::exists(out + "/map.csv"));
  const auto resumed = test::run_drft("dem map " + cfg + " -o " + out + " --threads 2 --resume -q", dir);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(test::slurp(out + "/map.csv"), test::slurp(dir + "/clean/map.csv"));
  EXPECT_EQ(test::slurp(out + "/map.png"), test::slurp(dir + "/clean/map.png"));
  const auto j = nlohmann::json::parse(test::slurp(out + "/map.json"));
  EXPECT_GE(j["counts"]["from_checkpoint"].get<std::size_t>(), before);
  // The finished map keeps its checkpoint: --resume again rebuilds every output without a new case.
  ASSERT_EQ(test::checkpoint_rows(checkpoint), 16u);
  std::filesystem::remove(out + "/map.csv");
  const auto again = test::run_drft("dem map " + cfg + " -o " + out + " --threads 2 --resume -q", dir);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(test::slurp(out + "/map.csv"), test::slurp(dir + "/clean/map.csv"));
  EXPECT_EQ(nlohmann::json::parse(test::slurp(out + "/map.json"))["counts"]["solved_this_run"].get<std::size_t>(), 0u);
}

// After a killed MPI run some finished cases are only in a rank's own checkpoint: --resume reads
// them (and the finished map drops the rank file), so no case runs again.
TEST(DemMap, ResumeReadsTheRanksCheckpoints) {
  const std::string dir = test::scratch_dir("dem_map_rank_resume");
  const std::string cfg = tiny_config(dir);
  const std::string out = dir + "/out";
  ASSERT_EQ(test::run_drft("dem map " + cfg + " -o " + out + " --threads 2 -q --no-pictures", dir).code, 0);
  const std::string clean = test::slurp(out + "/map.csv");
  std::istringstream lines(test::slurp(out + "/map.checkpoint"));
  std::string header, line, own, rank;
  std::getline(lines, header);
  for (int k = 0; std::getline(lines, line); ++k) (k % 2 ? rank : own) += line + "\n";
  std::ofstream(out + "/map.checkpoint") << header << "\n" << own;
  std::ofstream(out + "/map.checkpoint.rank1") << header << "\n" << rank;
  std::filesystem::remove(out + "/map.csv");
  const auto r = test::run_drft("dem map " + cfg + " -o " + out + " --threads 2 --resume -q --no-pictures", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(test::slurp(out + "/map.json"))["counts"]["solved_this_run"].get<std::size_t>(), 0u);
  EXPECT_EQ(test::slurp(out + "/map.csv"), clean);
  EXPECT_FALSE(std::filesystem::exists(out + "/map.checkpoint.rank1"));
  EXPECT_EQ(test::checkpoint_rows(out + "/map.checkpoint"), 16u);
}

// The same config named from another directory (a relative bed path inside it) resumes the same map.
TEST(DemMap, ResumeDoesNotDependOnTheWorkingDirectory) {
  const std::string dir = test::scratch_dir("dem_map_cwd");
  const std::string data = std::string(DRFT_SOURCE_DIR) + "/tests/data/dem_map";
  std::filesystem::copy_file(data + "/tiny_bed.json", dir + "/tiny_bed.json");
  nlohmann::json c = nlohmann::json::parse(test::slurp(data + "/tiny_map.json"));
  c["bed"]["config"] = "tiny_bed.json";
  std::ofstream(dir + "/map.json") << c.dump(2);
  const std::filesystem::path here = std::filesystem::current_path();
  std::filesystem::current_path(dir);  // the first run names the config relative to its folder
  const int first = test::run_drft("dem map map.json -o out --threads 2 -q --no-pictures", dir).code;
  std::filesystem::current_path(here);
  ASSERT_EQ(first, 0);
  const auto again = test::run_drft("dem map " + dir + "/map.json -o " + dir + "/out --resume -q --no-pictures", dir);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(test::slurp(dir + "/out/map.json"))["counts"]["solved_this_run"].get<std::size_t>(), 0u);
}

TEST(DemMap, ALaunchOutsideTheBedIsRefusedBeforeAnyCase) {
  const std::string dir = test::scratch_dir("dem_map_outside");
  const auto r = test::run_drft("dem map " + tiny_config(dir, {{"launch", {{"x_m", 5.0}}}}) + " -o " + dir + "/out -q", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("launch.x_m = 5: the launch point must lie inside the bed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/map.csv"));
}

TEST(DemMap, UnknownKeysNameTheirPath) {
  const std::string dir = test::scratch_dir("dem_map_typo");
  const auto r = test::run_drft("dem map " + tiny_config(dir, {{"map", {{"position", 3}}}}) + " -o " + dir + "/out -q", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("map.position: unknown key; did you mean \"positions\"?"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace drft
