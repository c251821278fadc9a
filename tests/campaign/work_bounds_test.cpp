// Map bounds (docs/errors.md, "Bounds on derived work"): the cell limit that --force cannot lift,
// the checkpoint size a map can have written, and refinement that stops when its queue does.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../../tools/campaign/map_refine.hpp"
#include "drft/campaign/map_axes.hpp"
#include "drft/campaign/map_checkpoint.hpp"
#include "drft/common/error.hpp"

namespace drft {
namespace {

MapAxes axes(long n_fr, long n_angle, std::size_t gravities) {
  MapAxes a;
  a.froude = {1.0, 10.0, n_fr};
  a.angle_deg = {10.0, 80.0, n_angle};
  a.gravities_mps2.assign(gravities, 9.81);
  return a;
}

std::string cell_limit_error(const MapAxes& a, bool force) {
  try {
    check_cell_limit(a, force);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MapBounds, ForceLiftsTheSoftLimitOnly) {
  EXPECT_NE(cell_limit_error(axes(10000, 10000, 1), false).find("needs --force"), std::string::npos);
  EXPECT_EQ(cell_limit_error(axes(10000, 10000, 1), true), "");  // 1e8 cells
  const std::string e = cell_limit_error(axes(1000000000, 1000000000, 3), true);
  EXPECT_NE(e.find("= 3e+18 cells: at most 1e9 cells, even with --force"), std::string::npos) << e;
}

TEST(MapBounds, CheckpointLargerThanTheMapCouldWriteIsRefused) {
  EXPECT_NO_THROW(check_checkpoint_size("c", 24.0 * kMaxCheckpointLineBytes, 24));
  EXPECT_THROW(check_checkpoint_size("c", 1e6, 24), ConfigError);
  const std::string dir = std::string(DRFT_BUILD_DIR) + "/test-out/campaign/bounds";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/map.checkpoint";
  std::ofstream(path) << "drft-map-checkpoint v1 0123456789abcdef\n" << std::string(200000, 'x') << "\n";
  try {
    (void)read_checkpoint(path, "0123456789abcdef", 4);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("more than a map of 4 cases can write"), std::string::npos) << e.what();
  }
}

TEST(MapBounds, CheckpointTextParsesWithoutAFile) {
  const std::string text =
      "drft-map-checkpoint v1 00000000000000aa\n"
      "3 0 0 12 0.5 2 0.001 1 20 -0.5 3 ||\n"
      "99 0 0 12 0.5 2 0.001 1 20 -0.5 3 ||\n"  // outside a 10-cell grid: dropped
      "4 1 0 12 0.5";                            // truncated last line: dropped
  const RowStore rows = parse_checkpoint(text, "text", "00000000000000aa", 10);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows.at(3).outcome, Outcome::Ricochet);
  EXPECT_THROW(parse_checkpoint(text, "text", "00000000000000bb", 10), ConfigError);
}

TEST(MapRefinement, QueueAskingForSolvedCellsDoesNotAdvance) {
  RowStore solved;
  solved[5] = MapRow{};
  EXPECT_TRUE(detail::queue_advances({1, 2, 3}, solved));
  EXPECT_FALSE(detail::queue_advances({1, 5}, solved));
  EXPECT_TRUE(detail::queue_advances({}, solved));
}

}  // namespace
}  // namespace drft
