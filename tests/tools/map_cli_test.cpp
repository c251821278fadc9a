// drft map end to end: thread invariance, failure isolation, bad specs, map.json and pictures.
#include <gtest/gtest.h>

#include <cairo.h>

#include <map>
#include <vector>

#include "drft/campaign/map_grid.hpp"
#include "map_cli_util.hpp"
#include "map_render.hpp"

namespace drft {
namespace {

using test::run_drft;
using test::slurp;


TEST(MapCli, CsvIsByteIdenticalForOneAndManyThreads) {
  const std::string dir = test::scratch_dir("threads");
  const std::string cfg = test::write_config(dir, test::small_map_config(9, 7));
  for (const char* mode : {"full", "adaptive"}) {
    const std::string set = std::string(" --set map.refine.mode=") + mode + " --set map.refine.coarse_step=2";
    const auto a = run_drft("map " + cfg + " -o " + dir + "/t1 --threads 1 --no-pictures -q" + set, dir);
    const auto b = run_drft("map " + cfg + " -o " + dir + "/t3 --threads 3 --no-pictures -q" + set, dir);
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    const std::string csv1 = slurp(dir + "/t1/map.csv"), csv3 = slurp(dir + "/t3/map.csv");
    EXPECT_EQ(test::count_lines(csv1), 1u + 2u * 9u * 7u) << mode;
    EXPECT_EQ(csv1, csv3) << mode;
  }
}

TEST(MapCli, AFailedCaseIsReportedAndTheMapCompletes) {
  const std::string dir = test::scratch_dir("failure");
  const std::string cfg = test::write_config(dir, test::small_map_config(5, 4));
  const auto r = run_drft("map " + cfg + " -o " + dir + "/out --threads 2 --no-pictures -q "
                          "--set 'map.debug.fail_cells=[[1,2,3]]'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = test::csv_rows(slurp(dir + "/out/map.csv"));
  ASSERT_EQ(rows.size(), 40u);
  const std::size_t bad = (1 * 4 + 2) * 5 + 3;  // gravity 1, angle 2, Fr 3
  ASSERT_EQ(rows[bad].size(), 13u);
  EXPECT_EQ(rows[bad][4], "unresolved");
  EXPECT_EQ(rows[bad][8], "failed: injected failure (map.debug.fail_cells)");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k != bad) {
      EXPECT_EQ(rows[k][8], "ok") << k;
    }
  }
  const auto j = nlohmann::json::parse(slurp(dir + "/out/map.json"));
  EXPECT_EQ(j["counts"]["failed"], 1);
  EXPECT_EQ(j["gravities"][1]["counts"]["failed"], 1);
}

TEST(MapCli, BadSpecsExitWithStatusTwoNamingThePath) {
  const std::string dir = test::scratch_dir("bad");
  const std::string cfg = test::write_config(dir, test::small_map_config(5, 4));
  struct Case {
    std::string set, expect;
  };
  const std::vector<Case> cases = {
      {"map.froude.count=0", "map.froude.count = 0"},
      {"map.angle_deg.min=75", "map.angle_deg.max = 70: must be >= min"},
      {"map.froude.count=1000000 --set map.angle_deg.count=100", "more than 1e7 cells needs --force"},
      {"map.refine.mode=coarse", "map.refine.mode = \"coarse\""},
      {"gravity=[]", "gravity = []"},
  };
  for (const auto& c : cases) {
    const auto r = run_drft("map " + cfg + " -o " + dir + "/out --set " + c.set, dir);
    EXPECT_EQ(r.code, 2) << c.set;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.set << ": " << r.err;
    EXPECT_EQ(test::count_lines(r.err), 1u) << r.err;
  }
  const auto big = run_drft("map " + cfg + " -o " + dir + "/out --set map.froude.count=1000000000"
                            " --set map.angle_deg.count=1000000000", dir);
  EXPECT_EQ(big.code, 2);
  EXPECT_NE(big.err.find("map.angle_deg.count x map.froude.count x gravity"), std::string::npos) << big.err;
}

TEST(MapCli, MapJsonAgreesWithTheCsv) {
  const std::string dir = test::scratch_dir("json");
  const std::string cfg = test::write_config(dir, test::small_map_config(8, 6));
  const auto r = run_drft("map " + cfg + " -o " + dir + "/out --threads 2 --no-pictures", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("cross-gravity agreement"), std::string::npos) << r.out;
  const auto rows = test::csv_rows(slurp(dir + "/out/map.csv"));
  std::map<std::string, int> earth, bennu;
  int same = 0;
  for (std::size_t k = 0; k < 48; ++k) {
    ++earth[rows[k][4]];
    ++bennu[rows[48 + k][4]];
    same += rows[k][4] == rows[48 + k][4];
    EXPECT_EQ(rows[k][1], rows[48 + k][1]);  // same Fr grid at both gravities
  }
  const auto j = nlohmann::json::parse(slurp(dir + "/out/map.json"));
  for (const char* o : {"ricochet", "roll_out", "full_stop"}) {
    EXPECT_EQ(j["gravities"][0]["counts"][o].get<int>(), earth[o]) << o;
    EXPECT_DOUBLE_EQ(j["gravities"][1]["area_fractions"][o].get<double>(), bennu[o] / 48.0) << o;
  }
  EXPECT_DOUBLE_EQ(j["cross_gravity_agreement"]["all"].get<double>(), same / 48.0);
  EXPECT_EQ(j["counts"]["impacts_solved"], 96);
  EXPECT_EQ(j["grid"]["cells"], 96);
  EXPECT_TRUE(j["metadata"].contains("git_hash"));
  EXPECT_EQ(j["config"]["medium"]["name"], "generic_li2013");
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/map.checkpoint"));
}

struct Rgb {
  int r, g, b;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

Rgb pixel(cairo_surface_t* s, double x, double y) {
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  const auto* p = reinterpret_cast<const std::uint32_t*>(data + static_cast<int>(y) * stride) + static_cast<int>(x);
  return {static_cast<int>((*p >> 16) & 0xff), static_cast<int>((*p >> 8) & 0xff), static_cast<int>(*p & 0xff)};
}

TEST(MapCli, PictureIsADecodablePngWithTheOutcomeColours) {
  const std::string dir = test::scratch_dir("png");
  const std::string cfg = test::write_config(dir, test::small_map_config(6, 5));
  const auto r = run_drft("map " + cfg + " -o " + dir + "/out -q --set 'map.debug.fail_cells=[[1,4,0]]'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  cairo_surface_t* png = cairo_image_surface_create_from_png((dir + "/out/map.png").c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const cli::PictureLayout layout = cli::picture_layout(2);
  EXPECT_EQ(cairo_image_surface_get_width(png), layout.width);
  EXPECT_EQ(cairo_image_surface_get_height(png), layout.height);
  const std::map<std::string, Rgb> colour = {
      {"full_stop", {0, 0, 0}}, {"roll_out", {255, 140, 0}}, {"ricochet", {255, 255, 255}}, {"failed", {220, 20, 20}}};
  const auto rows = test::csv_rows(slurp(dir + "/out/map.csv"));
  const MapGrid grid({9.81, 6.27e-5}, std::vector<double>(6), std::vector<double>(5));
  std::map<std::string, int> seen;
  for (std::size_t cell = 0; cell < rows.size(); ++cell) {
    const MapCase c = grid.at(cell);
    const std::string key = rows[cell][8] == "ok" ? rows[cell][4] : "failed";
    double x = 0, y = 0;
    cli::cell_centre(layout, grid, c.gravity_index, c.angle_index, c.froude_index, x, y);
    const Rgb got = pixel(png, x, y);
    EXPECT_TRUE(got == colour.at(key)) << "cell " << cell << " " << key << ": " << got.r << "," << got.g << "," << got.b;
    ++seen[key];
  }
  EXPECT_EQ(seen["failed"], 1);
  EXPECT_GE(seen.size(), 3u);  // the small map shows several outcomes
  cairo_surface_destroy(png);
  const std::string svg = slurp(dir + "/out/map.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace drft

namespace drft {
namespace {

// The real solver on a small grid: the adaptive map reproduces the full one from a fraction of the cases.
TEST(MapCli, AdaptiveMapMatchesTheFullMapWithTheSolver) {
  const std::string dir = test::scratch_dir("adaptive");
  nlohmann::json config = test::small_map_config(41, 41);
  config["gravity"] = {"moon"};
  config["medium"] = std::string(DRFT_SOURCE_DIR) + "/data/media/paper_fit.json";
  const std::string cfg = test::write_config(dir, config);
  const auto full = run_drft("map " + cfg + " -o " + dir + "/full -q --no-pictures", dir);
  const auto adaptive = run_drft("map " + cfg + " -o " + dir + "/adaptive -q --no-pictures "
                                 "--set map.refine.mode=adaptive --set map.refine.coarse_step=8", dir);
  ASSERT_EQ(full.code, 0) << full.err;
  ASSERT_EQ(adaptive.code, 0) << adaptive.err;
  const auto a = test::csv_rows(slurp(dir + "/full/map.csv")), b = test::csv_rows(slurp(dir + "/adaptive/map.csv"));
  ASSERT_EQ(a.size(), 41u * 41u);
  ASSERT_EQ(b.size(), a.size());
  std::size_t same = 0, solved = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    same += a[k][4] == b[k][4];
    solved += b[k][8] != "inferred";
    if (b[k][8] == "ok") {
      EXPECT_EQ(a[k], b[k]) << k;  // a solved cell is the same impact, whatever the mode
    }
  }
  EXPECT_GE(static_cast<double>(same) / static_cast<double>(a.size()), 0.99);
  EXPECT_LE(static_cast<double>(solved) / static_cast<double>(a.size()), 0.5);
  const auto j = nlohmann::json::parse(slurp(dir + "/adaptive/map.json"));
  EXPECT_EQ(j["counts"]["impacts_solved"].get<std::size_t>(), solved);
}

}  // namespace
}  // namespace drft
