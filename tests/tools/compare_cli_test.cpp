// drft compare on two small hand-written maps whose agreement, confusion and ratios are known by
// construction; and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "map_cli_util.hpp"

namespace drft {
namespace {

void write_csv(const std::string& dir, const std::string& text) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/map.csv") << text;
}

// Reference (DEM-like, two positions per cell) on Fr {5, 10} x angle {20, 60} at Earth:
//   (5, 20)  ricochet, ricochet   depth 0.4 / 0.6, exit Fr 2 / 4, exit angle 10 / 20 deg
//   (10, 20) ricochet, full_stop  -> mixed, counted apart
//   (5, 60)  full_stop x 2        depth 2
//   (10, 60) roll_out x 2         depth 1
const char* kReference =
    "gravity_mps2,froude,angle_deg,speed_mps,outcome,max_depth_over_radius,end_time_scaled,steps,status,position,"
    "launch_x_m,exit_froude,exit_angle_deg\n"
    "9.81,5,20,1,ricochet,0.4,1,10,ok,0,0.1,2,10\n"
    "9.81,5,20,1,ricochet,0.6,1,10,ok,1,0.11,4,20\n"
    "9.81,10,20,2,ricochet,0.5,1,10,ok,0,0.1,5,12\n"
    "9.81,10,20,2,full_stop,1.5,1,10,ok,1,0.11,,\n"
    "9.81,5,60,1,full_stop,2,1,10,ok,0,0.1,,\n"
    "9.81,5,60,1,full_stop,2,1,10,ok,1,0.11,,\n"
    "9.81,10,60,2,roll_out,1,1,10,ok,0,0.1,,\n"
    "9.81,10,60,2,roll_out,1,1,10,ok,1,0.11,,\n";

// Prediction (DRFT-like, one row per cell): ricochet at depth 0.75 (ratio 1.5), exit Fr 3.3 (ratio
// 1.1), exit angle 14 (difference -1); full_stop on the mixed cell; full_stop at depth 1 (ratio 0.5);
// full_stop where the reference rolled out.
const char* kPrediction =
    "gravity_mps2,froude,angle_deg,speed_mps,outcome,max_depth_over_radius,end_time_scaled,steps,status,exit_froude,"
    "exit_angle_deg\n"
    "9.81,5,20,1,ricochet,0.75,1,10,ok,3.3,14\n"
    "9.81,10,20,2,full_stop,1,1,10,ok,,\n"
    "9.81,5,60,1,full_stop,1,1,10,ok,,\n"
    "9.81,10,60,2,full_stop,2,1,10,ok,,\n";

TEST(CompareCli, KnownAgreementConfusionAndRatios) {
  const std::string dir = test::scratch_dir("compare_known");
  write_csv(dir + "/dem", kReference);
  write_csv(dir + "/drft", kPrediction);
  const auto r = test::run_drft("compare " + dir + "/dem " + dir + "/drft -o " + dir + "/out", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("agreement 66.7 %"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/compare.png"));
  const auto j = nlohmann::json::parse(test::slurp(dir + "/out/compare.json"));
  const auto& a = j["all"];
  EXPECT_EQ(a["cells"], 4);
  EXPECT_EQ(a["decided_in_both"], 3);
  EXPECT_EQ(a["agreeing"], 2);
  EXPECT_EQ(a["counted_apart"]["mixed"], 1);
  const nlohmann::json confusion = {{1, 0, 0}, {0, 0, 1}, {0, 0, 1}};
  EXPECT_EQ(a["confusion"]["counts"], confusion);
  EXPECT_NEAR(a["max_depth_ratio"]["median"].get<double>(), 1.0, 1e-12);  // of 1.5 and 0.5
  EXPECT_NEAR(a["max_depth_ratio"]["worst"].get<double>(), 0.5, 1e-12);   // farthest from 1 in log
  EXPECT_NEAR(a["exit_froude_ratio"]["median"].get<double>(), 1.1, 1e-12);
  EXPECT_NEAR(a["exit_angle_difference_deg"]["median"].get<double>(), -1.0, 1e-12);
  ASSERT_EQ(j["gravities"].size(), 1u);
  EXPECT_EQ(j["gravities"][0]["agreeing"], 2);
}

TEST(CompareCli, MapsWithoutACommonCellOrAMissingMapExitTwo) {
  const std::string dir = test::scratch_dir("compare_bad");
  write_csv(dir + "/dem", kReference);
  write_csv(dir + "/moon",
            "gravity_mps2,froude,angle_deg,speed_mps,outcome,max_depth_over_radius,end_time_scaled,steps,status\n"
            "1.62,5,20,1,ricochet,0.75,1,10,ok\n");
  const auto none = test::run_drft("compare " + dir + "/dem " + dir + "/moon -o " + dir + "/out -q", dir);
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("share no cell"), std::string::npos) << none.err;
  const auto missing = test::run_drft("compare " + dir + "/dem " + dir + "/nothing -o " + dir + "/out -q", dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find(dir + "/nothing"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/compare.json"));
}

}  // namespace
}  // namespace drft
