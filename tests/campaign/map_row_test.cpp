// map.csv rows and checkpoint lines.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "drft/campaign/map_row.hpp"

namespace drft {
namespace {

TEST(MapRow, CheckpointLinesRoundTripExactly) {
  MapRow r;
  r.outcome = Outcome::RollOut;
  r.status = RowStatus::Ok;
  r.max_depth_over_radius = 0.1 + 0.2;  // not exactly representable in a short decimal
  r.end_time_scaled = 1.0 / 3.0;
  r.steps = 321;
  std::string line = checkpoint_line(42, r);
  ASSERT_EQ(line.back(), '\n');
  line.pop_back();
  CellIndex cell = 0;
  MapRow back;
  ASSERT_TRUE(parse_checkpoint_line(line, cell, back));
  EXPECT_EQ(cell, 42u);
  EXPECT_EQ(back.outcome, Outcome::RollOut);
  EXPECT_EQ(back.status, RowStatus::Ok);
  EXPECT_EQ(back.max_depth_over_radius, r.max_depth_over_radius);
  EXPECT_EQ(back.end_time_scaled, r.end_time_scaled);
  EXPECT_EQ(back.steps, 321);
  EXPECT_TRUE(std::isnan(back.exit_froude));
}

TEST(MapRow, ExitAndEndFieldsRoundTripAndOldLinesStillParse) {
  MapRow r;
  r.outcome = Outcome::Ricochet;
  r.status = RowStatus::Ok;
  r.exit_froude = 1.0 / 7.0;
  r.exit_angle_deg = 0.1 + 0.7;
  r.final_depth_over_radius = -1.0 / 9.0;
  r.travel_over_radius = 2.0 / 3.0;
  std::string line = checkpoint_line(5, r);
  line.pop_back();
  CellIndex cell = 0;
  MapRow back;
  ASSERT_TRUE(parse_checkpoint_line(line, cell, back));
  EXPECT_EQ(back.exit_froude, r.exit_froude);
  EXPECT_EQ(back.exit_angle_deg, r.exit_angle_deg);
  EXPECT_EQ(back.final_depth_over_radius, r.final_depth_over_radius);
  EXPECT_EQ(back.travel_over_radius, r.travel_over_radius);
  // A line of the earlier format (no exit and end fields) written before they existed.
  ASSERT_TRUE(parse_checkpoint_line("17 2 0 250 1.5 33.25 0.001 ||", cell, back));
  EXPECT_EQ(cell, 17u);
  EXPECT_EQ(back.outcome, Outcome::FullStop);
  EXPECT_EQ(back.max_depth_over_radius, 1.5);
  EXPECT_TRUE(std::isnan(back.exit_froude));
  ASSERT_TRUE(parse_checkpoint_line("18 3 3 9 nan nan 0 |t_max reached in contact|", cell, back));
  EXPECT_EQ(back.reason, "t_max reached in contact");
}

TEST(MapRow, FailedRowsKeepTheirReasonAndTruncatedLinesAreRejected) {
  const MapRow f = failed_row("CVODE, flag -3\nsecond line");
  std::string line = checkpoint_line(7, f);
  line.pop_back();
  CellIndex cell = 0;
  MapRow back;
  ASSERT_TRUE(parse_checkpoint_line(line, cell, back));
  EXPECT_EQ(back.status, RowStatus::Failed);
  EXPECT_TRUE(std::isnan(back.max_depth_over_radius));
  EXPECT_EQ(back.reason, "CVODE; flag -3 second line");
  for (std::size_t cut = 0; cut < line.size(); ++cut) {
    EXPECT_FALSE(parse_checkpoint_line(line.substr(0, cut), cell, back)) << line.substr(0, cut);
  }
}

TEST(MapRow, CsvRowHasTheContractColumns) {
  MapCase c;
  c.gravity_mps2 = 9.81;
  c.froude = 24.87;
  c.angle_deg = 45;
  MapRow r;
  r.outcome = Outcome::Ricochet;
  r.status = RowStatus::Ok;
  r.max_depth_over_radius = 1.25;
  r.end_time_scaled = 3.5;
  r.steps = 99;
  std::ostringstream out;
  write_csv_row(out, c, 0.00808, r);
  EXPECT_EQ(out.str(), "9.81,24.87,45,7.001901054,ricochet,1.25,3.5,99,ok,,,,\n");
  r.exit_froude = 3.25;
  r.exit_angle_deg = 21.5;
  r.final_depth_over_radius = -0.5;
  r.travel_over_radius = 4;
  std::ostringstream with_exit;
  write_csv_row(with_exit, c, 0.00808, r);
  EXPECT_EQ(with_exit.str(), "9.81,24.87,45,7.001901054,ricochet,1.25,3.5,99,ok,3.25,21.5,-0.5,4\n");
  std::ostringstream inferred;
  write_csv_row(inferred, c, 0.00808, inferred_row(Outcome::FullStop));
  EXPECT_EQ(inferred.str(), "9.81,24.87,45,7.001901054,full_stop,,,,inferred,,,,\n");
  EXPECT_EQ(std::string(map_csv_header()),
            "gravity_mps2,froude,angle_deg,speed_mps,outcome,max_depth_over_radius,end_time_scaled,steps,status");
  EXPECT_EQ(std::string(map_csv_tail_header()), "exit_froude,exit_angle_deg,final_depth_over_radius,travel_over_radius");
}

}  // namespace
}  // namespace drft
