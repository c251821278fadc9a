// The map explorer page (map.html): escaping of the embedded data, the CSP, the data export against
// map.csv, `drft report` and its errors, and the one-gravity map.png layout. The page in a real
// browser is tested by tests/browser/.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <filesystem>

#include "drft/campaign/map_paths.hpp"
#include "map_cli_util.hpp"
#include "map_page.hpp"
#include "map_page_data.hpp"

namespace drft {
namespace {

using test::run_drft;
using test::slurp;

// The JSON of the page's data block.
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"drft-data\">";
  const std::size_t a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = html.find("</script>", a);
  EXPECT_NE(b, std::string::npos);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}


TEST(MapPage, ScriptSafeJsonEscapesEverythingThatCouldEndTheBlock) {
  const std::string hostile = "</script><script>alert(1)</script> & <!-- \xE2\x80\xA8 \xE2\x80\xA9";
  const nlohmann::json j = {{"name", hostile}};
  const std::string text = cli::script_safe_json(j);
  for (const char* bad : {"<", ">", "&", "\xE2\x80\xA8", "\xE2\x80\xA9"}) {
    EXPECT_EQ(text.find(bad), std::string::npos) << bad;
  }
  EXPECT_NE(text.find("\\u003c/script\\u003e"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text)["name"], hostile);  // the same string back
}

TEST(MapPage, InvalidUtf8IsReplacedNotFatal) {
  const nlohmann::json j = {{"name", std::string("bad \xFF byte")}};
  EXPECT_NO_THROW(nlohmann::json::parse(cli::script_safe_json(j)));
}

TEST(MapPage, CspHashesAreBase64OfTheDigests) {
  // SHA-256 of the empty string.
  EXPECT_EQ(cli::hex_to_base64("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"),
            "47DEQpj8HBSa+/TImW+5JCeuQeRkm5NMpJWZG3hSuFU=");
  EXPECT_EQ(cli::hex_to_base64("666f6f"), "Zm9v");
  EXPECT_EQ(cli::hex_to_base64("666f"), "Zm8=");
  const std::string csp = cli::map_page_csp();
  EXPECT_NE(csp.find("default-src 'none'"), std::string::npos);
  EXPECT_NE(csp.find("connect-src 'none'"), std::string::npos);
  EXPECT_EQ(csp.find("unsafe-inline"), std::string::npos);
  EXPECT_EQ(csp.find("unsafe-eval"), std::string::npos);
}

TEST(MapPage, PathPlanKeepsEveryCellOfSmallMapsAndSubsamplesLargeOnes) {
  const PathPlan small = path_plan(55, 65, 1);
  EXPECT_EQ(small.stride, 1u);
  EXPECT_GE(small.max_points, 24u);
  const PathPlan large = path_plan(257, 257, 1);
  EXPECT_GT(large.stride, 1u);
  EXPECT_LE(large.slots(257, 257), kMaxSubsampledPaths);
  EXPECT_LE(static_cast<double>(large.slots(257, 257) * large.max_points) * 24.0, kPathBudgetBytes * 1.2);
}

TEST(MapPage, ReducedPathKeepsEndsAndRespectsTheLimit) {
  CasePath full;
  for (int k = 0; k <= 1000; ++k) {
    full.t.push_back(0.01 * k);
    full.x.push_back(0.02 * k);
    full.z.push_back(std::sin(0.01 * k));
  }
  const CasePath r = reduce_path(full, 50);
  ASSERT_EQ(r.t.size(), 50u);
  EXPECT_DOUBLE_EQ(r.t.front(), 0.0);
  EXPECT_DOUBLE_EQ(r.t.back(), 10.0);
  EXPECT_DOUBLE_EQ(r.x.back(), 20.0);
}

// The embedded JSON round-trips to the map.csv values, cell by cell.
TEST(MapPage, EmbeddedDataRoundTripsToMapCsv) {
  const std::string dir = test::scratch_dir("page_roundtrip");
  const std::string cfg = test::write_config(dir, test::small_map_config(6, 5));
  const auto r = run_drft("map " + cfg + " -o " + dir + "/out -q --set 'map.debug.fail_cells=[[1,2,3]]'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(dir + "/out/map.html"));
  ASSERT_TRUE(std::filesystem::exists(dir + "/out/map_trajectories.json"));
  const nlohmann::json data = page_data(slurp(dir + "/out/map.html"));
  ASSERT_EQ(data["maps"].size(), 1u);
  const nlohmann::json& m = data["maps"][0];
  EXPECT_EQ(m["kind"], "drft");
  EXPECT_EQ(m["medium"], "generic_li2013");
  ASSERT_EQ(m["froude"].size(), 6u);
  ASSERT_EQ(m["angle_deg"].size(), 5u);
  ASSERT_EQ(m["gravities"].size(), 2u);
  const auto rows = test::csv_rows(slurp(dir + "/out/map.csv"));
  ASSERT_EQ(rows.size(), 60u);
  const auto num = [](const std::string& s) { return s.empty() ? std::nan("") : std::stod(s); };
  const auto same = [](const nlohmann::json& j, double v) { return std::isnan(v) ? j.is_null() : j.get<double>() == v; };
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t g = k / 30, cell = k % 30, ia = cell / 6, jf = cell % 6;
    const auto& row = rows[k];
    EXPECT_EQ(m["gravities"][g]["g"].get<double>(), num(row[0])) << k;
    EXPECT_EQ(m["froude"][jf].get<double>(), num(row[1])) << k;
    EXPECT_EQ(m["angle_deg"][ia].get<double>(), num(row[2])) << k;
    const auto& pos = m["cells"][g]["pos"][0];
    EXPECT_EQ(std::string(1, pos["code"].get<std::string>()[cell]), std::string(1, cli::page_code(row[4], row[8]))) << k;
    EXPECT_TRUE(same(pos["depth"][cell], num(row[5]))) << k << " " << row[5];
    EXPECT_TRUE(same(pos["end"][cell], num(row[6]))) << k << " " << row[6];
  }
  EXPECT_EQ(m["cells"][1]["code"].get<std::string>()[2 * 6 + 3], '4');  // the injected failure
  // Froude-exact: one set of paths, one per cell of the first gravity, within the point limit.
  const nlohmann::json& paths = m["paths"];
  EXPECT_TRUE(paths["froude_exact"].get<bool>());
  EXPECT_EQ(paths["stride"], 1);
  ASSERT_EQ(paths["sets"].size(), 1u);
  ASSERT_EQ(paths["sets"][0][0].size(), 30u);
  for (const auto& p : paths["sets"][0][0]) {
    ASSERT_TRUE(p.is_object());
    EXPECT_GE(p["t"].size(), 2u);
    EXPECT_LE(p["t"].size(), paths["max_points"].get<std::size_t>());
    EXPECT_EQ(p["x"].size(), p["t"].size());
    EXPECT_EQ(p["z"].size(), p["t"].size());
  }
  // The max depth of each stored path is the map's.
  const auto& first = paths["sets"][0][0][0];
  EXPECT_NEAR(first["m"][2].get<double>(), num(rows[0][5]), 1e-3);
}

TEST(MapPage, CollectingTrajectoriesLeavesMapCsvUnchanged) {
  const std::string dir = test::scratch_dir("page_same_csv");
  const std::string cfg = test::write_config(dir, test::small_map_config(5, 4));
  ASSERT_EQ(run_drft("map " + cfg + " -o " + dir + "/with -q --no-pictures", dir).code, 0);
  ASSERT_EQ(run_drft("map " + cfg + " -o " + dir + "/without -q --no-pictures --no-html", dir).code, 0);
  EXPECT_EQ(slurp(dir + "/with/map.csv"), slurp(dir + "/without/map.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/with/map.html"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/without/map.html"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/without/map_trajectories.json"));
}

TEST(MapPage, ConfigStringsAreDataNotMarkup) {
  const std::string dir = test::scratch_dir("page_hostile");
  nlohmann::json medium = nlohmann::json::parse(slurp(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json"));
  const std::string hostile = "</script><script>alert(1)</script>";
  medium["name"] = hostile;
  std::ofstream(dir + "/medium.json") << medium.dump();
  nlohmann::json c = test::small_map_config(3, 3);
  c["medium"] = dir + "/medium.json";
  const auto r = run_drft("map " + test::write_config(dir, c) + " -o " + dir + "/out -q --no-pictures", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = slurp(dir + "/out/map.html");
  EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos);
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  std::size_t scripts = 0;
  for (std::size_t at = html.find("<script"); at != std::string::npos; at = html.find("<script", at + 1)) ++scripts;
  EXPECT_EQ(scripts, 2u);  // the data block and the page's own script
  EXPECT_EQ(page_data(html)["maps"][0]["medium"], hostile);
  EXPECT_NE(html.find("<meta http-equiv=\"Content-Security-Policy\""), std::string::npos);
  EXPECT_EQ(html.find("@DATA@"), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));  // the SVG namespace only
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

TEST(MapPage, ReportRebuildsThePageAndRejectsBadDirectories) {
  const std::string dir = test::scratch_dir("page_report");
  const std::string cfg = test::write_config(dir, test::small_map_config(3, 3));
  ASSERT_EQ(run_drft("map " + cfg + " -o " + dir + "/out -q --no-pictures", dir).code, 0);
  const std::string original = slurp(dir + "/out/map.html");
  const auto r = run_drft("report " + dir + "/out -o " + dir + "/again.html", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("again.html"), std::string::npos);
  // The same page but for the generator line (same build: identical).
  EXPECT_EQ(slurp(dir + "/again.html"), original);

  const auto missing = run_drft("report " + dir + "/nowhere", dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find(dir + "/nowhere"), std::string::npos) << missing.err;
  std::filesystem::create_directories(dir + "/empty");
  const auto empty = run_drft("report " + dir + "/empty", dir);
  EXPECT_EQ(empty.code, 2);
  EXPECT_NE(empty.err.find(dir + "/empty/map.json"), std::string::npos) << empty.err;
  std::filesystem::create_directories(dir + "/broken");
  std::filesystem::copy_file(dir + "/out/map.json", dir + "/broken/map.json");
  std::ofstream(dir + "/broken/map.csv") << "gravity_mps2,froude\n1,2\n";
  const auto broken = run_drft("report " + dir + "/broken", dir);
  EXPECT_EQ(broken.code, 2);
  EXPECT_NE(broken.err.find(dir + "/broken/map.csv"), std::string::npos) << broken.err;
  std::filesystem::create_directories(dir + "/bad_paths");
  std::filesystem::copy_file(dir + "/out/map.json", dir + "/bad_paths/map.json");
  std::filesystem::copy_file(dir + "/out/map.csv", dir + "/bad_paths/map.csv");
  std::ofstream(dir + "/bad_paths/map_trajectories.json") << "{\"format\": \"drft-map-trajectories/1\"}";
  const auto bad_paths = run_drft("report " + dir + "/bad_paths", dir);
  EXPECT_EQ(bad_paths.code, 2);
  EXPECT_NE(bad_paths.err.find(dir + "/bad_paths/map_trajectories.json"), std::string::npos) << bad_paths.err;
}

// The edge columns of the heading band and of the legend row are background: nothing is cut.
TEST(MapPage, OneGravityPictureFitsItsTitleAndLegend) {
  const std::string dir = test::scratch_dir("png_one_gravity");
  const std::string cfg = test::write_config(dir, test::small_map_config(4, 3));
  const auto r = run_drft("map " + cfg + " -o " + dir + "/out -q --no-html --set 'gravity=[\"earth\"]' "
                          "--set 'map.debug.fail_cells=[[0,0,0]]'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  cairo_surface_t* png = cairo_image_surface_create_from_png((dir + "/out/map.png").c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(png), h = cairo_image_surface_get_height(png);
  const unsigned char* data = cairo_image_surface_get_data(png);
  const int stride = cairo_image_surface_get_stride(png);
  const auto white = [&](int x, int y) {
    return (*reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x) & 0xffffff) == 0xffffff;
  };
  int dark_heading = 0, dark_legend = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_TRUE(white(x, y) && white(w - 1 - x, y)) << "heading cut at y " << y;
    for (int x = 0; x < w; ++x) dark_heading += !white(x, y);
  }
  for (int y = h - 40; y < h - 10; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_TRUE(white(x, y) && white(w - 1 - x, y)) << "legend cut at y " << y;
    for (int x = w / 2; x < w; ++x) dark_legend += !white(x, y);
  }
  EXPECT_GT(dark_heading, 100);  // there is a heading
  EXPECT_GT(dark_legend, 100);   // the legend reaches the right half
  cairo_surface_destroy(png);
}

}  // namespace
}  // namespace drft
