// Messages that say what to do: a config given to the wrong command names the right one, an unknown
// medium lists the media that exist, a diameter typed in millimetres is the diameter's error, unknown
// keys get "did you mean" in every config family, and progress written to a file is plain text.
//
// Independent answers: the media folder's listing (read here with std::filesystem), the config
// families of data/configs/ (each file's command is named in docs and README), the error contract of
// docs/errors.md ("error: <path>...", exit 2), and the definition of a plain line (no carriage return,
// no terminal escape).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tools/map_cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using drft::test::run_drft;

std::string cfg(const std::string& name) { return "'" + std::string(DRFT_SOURCE_DIR) + "/data/configs/" + name + "'"; }

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(DRFT_BUILD_DIR) / "test-out" / "cli_messages" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CliMessages, ConfigOfAnotherCommandNamesIt) {
  const std::string d = scratch("kind");
  struct Case {
    std::string command, config, right;
  };
  const Case cases[] = {{"run", "paper_map.json", "drft map"},
                        {"map", "paper_example.json", "drft run"},
                        {"dem impact", "dem_map_paper.json", "drft dem map"},
                        {"dem bed", "dem_impact.json", "drft dem impact"},
                        {"run", "calibrate_quick.json", "drft calibrate"}};
  for (const auto& c : cases) {
    const auto r = run_drft(c.command + " " + cfg(c.config) + " -o '" + d + "/o'", d);
    EXPECT_EQ(r.code, 2) << c.command << " " << c.config << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_TRUE(has(r.err, "looks like a `" + c.right + "` config")) << c.command << " " << c.config << ": " << r.err;
  }
  // A config of the right command with a plain mistake gets no such hint.
  const auto ok = run_drft("run " + cfg("paper_example.json") + " -o '" + d + "/o' --set launch.angle_deg=95", d);
  EXPECT_EQ(ok.code, 2);
  EXPECT_FALSE(has(ok.err, "looks like")) << ok.err;
}

TEST(CliMessages, UnknownMediumListsTheMedia) {
  const std::string d = scratch("medium");
  const auto r = run_drft("run " + cfg("paper_example.json") + " -o '" + d + "/o' --set medium=no_such_medium", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.err, "medium = \"no_such_medium\": medium file not found")) << r.err;
  int listed = 0;
  for (const auto& e : fs::directory_iterator(fs::path(DRFT_SOURCE_DIR) / "data" / "media")) {
    if (e.path().extension() != ".json") continue;
    EXPECT_TRUE(has(r.err, e.path().stem().string())) << e.path() << " not listed: " << r.err;
    ++listed;
  }
  EXPECT_GE(listed, 3);
}

TEST(CliMessages, DiameterInMillimetresIsTheDiameterError) {
  const std::string d = scratch("diameter");
  const auto r = run_drft("dem bed " + cfg("dem_bed.json") + " -o '" + d + "/o' --set grains.mean_diameter_m=2.4", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.err, "error: grains.mean_diameter_m = 2.4: must be in (0, 1] [m]")) << r.err;
  // A box too narrow for sensible grains says how wide it must be: 4 x 2.4 mm x (1 + 0.15) = 11.04 mm.
  const auto n = run_drft("dem bed " + cfg("dem_bed.json") + " -o '" + d + "/o' --set box.width_m=0.01", d);
  EXPECT_EQ(n.code, 2);
  EXPECT_TRUE(has(n.err, "box.width_m = 0.01: must be at least 4 largest grain diameters")) << n.err;
  EXPECT_TRUE(has(n.err, "0.01104 m")) << n.err;
}

TEST(CliMessages, DidYouMeanInEveryConfigFamily) {
  const std::string d = scratch("typo");
  struct Case {
    std::string command, config, set, key, suggestion;
  };
  const Case cases[] = {{"run", "paper_example.json", "launch.frode=5", "launch.frode", "froude"},
                        {"dem impact", "dem_impact.json", "projectile.radus_m=0.01", "projectile.radus_m", "radius_m"},
                        {"dem bed", "dem_bed.json", "grains.cont=10", "grains.cont", "count"},
                        {"dem intrude", "dem_intrude.json", "plate.sped_mps=0.1", "plate.sped_mps", "speed_mps"},
                        {"dem map", "dem_map_paper.json", "freeze.enabld=true", "freeze.enabld", "enabled"},
                        {"calibrate", "calibrate_quick.json", "plate.sped_mps=1", "plate.sped_mps", "speed_mps"}};
  for (const auto& c : cases) {
    const std::string out = c.command == "calibrate" ? " --work '" + d + "/w'" : " -o '" + d + "/o'";
    const auto r = run_drft(c.command + " " + cfg(c.config) + out + " --set " + c.set, d);
    EXPECT_EQ(r.code, 2) << c.command << ": " << r.err;
    EXPECT_TRUE(has(r.err, "error: " + c.key + ": unknown key; did you mean \"" + c.suggestion + "\"?"))
        << c.command << ": " << r.err;
  }
}

TEST(CliMessages, TypeNamesTakeTheirArticle) {
  const std::string d = scratch("article");
  const auto r = run_drft("run " + cfg("paper_example.json") + " -o '" + d + "/o' --set 'projectile.radius_m=[1]'", d);
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.err, "must be a number, not an array")) << r.err;
}

// --progress into a file: plain lines, the simulated time against its limit (a DEM impact ends long
// before its time limit, so a percentage of the limit would mislead).
TEST(CliMessages, DemProgressToAFileIsPlainText) {
  const std::string d = scratch("progress");
  const auto r = run_drft("dem impact " + cfg("dem_impact.json") + " -o '" + d + "/o' --progress " +
                              "--set outcome.t_max_scaled=3 --set output.frames=none",
                          d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "impact  sim time ")) << r.err;
  EXPECT_TRUE(has(r.err, "(limit ")) << r.err;
  EXPECT_TRUE(has(r.err, " done, elapsed ")) << r.err;
  EXPECT_FALSE(has(r.err, "\r")) << "carriage return in a file";
  EXPECT_FALSE(has(r.err, "\033")) << "terminal escape in a file";
  EXPECT_FALSE(has(r.err, "%")) << "a percentage of a time limit: " << r.err;
}

}  // namespace
