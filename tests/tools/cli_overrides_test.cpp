// Command-line overrides: --unset, --set of a path key relative to the working directory, and
// CLI11's own usage errors in the project's "error: ..." form (docs/errors.md).
//
// Independent answers: the Froude number of a launch speed, Fr = v / sqrt(g R), computed here; the
// working directory's absolute path from the operating system; the message contract of docs/errors.md
// (every error line starts with "error: ", bad usage exits 2).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "drft/common/error.hpp"
#include "tools/map_cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using drft::test::run_drft;

std::string read_text(const std::string& path) { return drft::test::slurp(path); }

// build/drft ARGS run from the working directory `cwd`.
drft::test::CommandResult run_drft_in(const std::string& cwd, const std::string& args) {
  const std::string out = cwd + "/cmd.out", err = cwd + "/cmd.err";
  const std::string cmd = "cd '" + cwd + "' && '" + DRFT_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  drft::test::CommandResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = drft::test::slurp(out);
  r.err = drft::test::slurp(err);
  return r;
}

std::string example() { return std::string(DRFT_SOURCE_DIR) + "/data/configs/paper_example.json"; }

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(DRFT_BUILD_DIR) / "test-out" / "cli_overrides" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

TEST(CliOverrides, UnsetLetsSpeedReplaceFroude) {
  const std::string out = scratch("speed");
  const double v = 1.2, g = 9.81, R = 0.00808;  // paper_example.json: Earth, R = 8.08 mm
  const auto r = run_drft("run '" + example() + "' -o '" + out + "' --unset launch.froude --set launch.speed_mps=1.2",
                          out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_NEAR(s["inputs"]["froude"].get<double>(), v / std::sqrt(g * R), 1e-9);
  EXPECT_NEAR(s["inputs"]["speed_mps"].get<double>(), v, 1e-12);
}

TEST(CliOverrides, BothOfAPairNamesTheUnset) {
  const std::string out = scratch("pair");
  const auto r = run_drft("run '" + example() + "' -o '" + out + "' --set launch.speed_mps=1.2", out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("error: launch.speed_mps = 1.2: give either froude or speed_mps"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--unset launch.froude"), std::string::npos) << r.err;
}

TEST(CliOverrides, UnsetOfAMissingKeyListsTheKeysThere) {
  const std::string out = scratch("missing");
  const auto r = run_drft("run '" + example() + "' -o '" + out + "' --unset launch.frode", out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("error: --unset launch.frode: \"launch\" has no key \"frode\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("froude"), std::string::npos) << r.err;
  const auto top = run_drft("run '" + example() + "' -o '" + out + "' --unset nope", out);
  EXPECT_EQ(top.code, 2);
  EXPECT_NE(top.err.find("the top level has no key \"nope\""), std::string::npos) << top.err;
}

TEST(CliOverrides, SplitSetIsAnErrorWithTheKeyValueHint) {
  const std::string out = scratch("split");
  const auto r = run_drft("run '" + example() + "' -o '" + out + "' --set gravity moon", out);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("--set gravity=moon"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
  const auto other = run_drft("run '" + example() + "' --no-such-flag", out);
  EXPECT_EQ(other.code, 2);
  EXPECT_EQ(other.err.rfind("error: ", 0), 0u) << other.err;
  EXPECT_EQ(other.err.find("hint: --set"), std::string::npos) << other.err;  // the hint is for --set only
}

// In process: which --set values are paths, and that they become absolute against the working directory.
TEST(CliOverrides, PathKeysAreRelativeToTheWorkingDirectory) {
  const fs::path cwd = fs::current_path();
  nlohmann::json root = {{"bed", "x.bed"}, {"medium", "generic_li2013"}, {"description", "d"}, {"bed2", {}}};
  drft::cli::apply_command_line(root,
                                {"bed=sub/b.bed", "medium=paper_fit", "description=a/b", "bed2.config=c.json",
                                 "bed2.path=/abs/x.dump"},
                                {});
  EXPECT_EQ(root["bed"], (cwd / "sub/b.bed").lexically_normal().string());
  EXPECT_EQ(root["medium"], "paper_fit");   // a preset name, not a path
  EXPECT_EQ(root["description"], "a/b");    // not a path key
  EXPECT_EQ(root["bed2"]["config"], (cwd / "c.json").lexically_normal().string());
  EXPECT_EQ(root["bed2"]["path"], "/abs/x.dump");
}

// End to end: a medium file given by a path relative to where the user stands, which does not exist
// relative to the config's folder.
TEST(CliOverrides, MediumPathFromTheWorkingDirectory) {
  const std::string work = scratch("cwd");
  fs::create_directories(work + "/mine");
  auto medium = nlohmann::json::parse(read_text(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json"));
  medium["lambda"] = 2.5;  // marks this copy
  std::ofstream(work + "/mine/m.json") << medium.dump(2);
  const auto r = run_drft_in(work, "run '" + example() + "' -o out --set medium=mine/m.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = nlohmann::json::parse(read_text(work + "/out/summary.json"));
  EXPECT_EQ(s["config"]["medium"]["lambda"], 2.5);
}

}  // namespace

namespace {

// --dry-run reads and checks, then writes nothing: the output directory is not even created.
TEST(CliOverrides, DryRunChecksAndWritesNothing) {
  const std::string d = scratch("dry");
  const std::string src = std::string(DRFT_SOURCE_DIR) + "/data/configs/";
  const std::string jobs[] = {"run '" + src + "paper_example.json'", "map '" + src + "paper_map.json'",
                              "dem bed '" + src + "dem_bed.json'", "dem impact '" + src + "dem_impact.json'",
                              "dem map '" + src + "dem_map_paper.json'"};
  for (const auto& job : jobs) {
    const auto r = run_drft(job + " -o '" + d + "/out' --dry-run", d);
    EXPECT_EQ(r.code, 0) << job << ": " << r.err;
    EXPECT_EQ(r.out.rfind("config OK: ", 0), 0u) << job << ": " << r.out;
    EXPECT_FALSE(fs::exists(d + "/out")) << job << " wrote its output directory";
  }
  const auto bad = run_drft("run '" + src + "paper_example.json' -o '" + d + "/out' --dry-run --set launch.angle_deg=95", d);
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("launch.angle_deg = 95"), std::string::npos) << bad.err;
  const auto cal = run_drft("calibrate '" + src + "calibrate_quick.json' --work '" + d + "/work' --dry-run", d);
  EXPECT_EQ(cal.code, 0) << cal.err;
  EXPECT_FALSE(fs::exists(d + "/work"));
}

}  // namespace
