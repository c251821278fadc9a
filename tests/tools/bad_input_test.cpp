// Bad-input corpus (tests/data/bad_configs/cases.json): every case runs the real CLI and must
// exit with status 2, name the JSON path (or file) and the rule on stderr, leave no file in the
// output directory (not even a temporary) and never die from a signal.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "map_cli_util.hpp"
#include "subprocess_util.hpp"

namespace drft {
namespace {

namespace fs = std::filesystem;

const std::string kCorpusDir = std::string(DRFT_SOURCE_DIR) + "/tests/data/bad_configs";

struct BadCase {
  std::string name;
  std::vector<std::string> command;  // "dem impact" -> {"dem", "impact"}
  std::string config;
  std::vector<std::string> args;
  std::vector<std::string> expect;
};

std::vector<BadCase> load_cases() {
  std::ifstream in(kCorpusDir + "/cases.json");
  if (!in) return {};
  const nlohmann::json j = nlohmann::json::parse(in);
  std::vector<BadCase> out;
  for (const auto& c : j.at("cases")) {
    BadCase b;
    b.name = c.at("name").get<std::string>();
    std::istringstream words(c.at("command").get<std::string>());
    for (std::string w; words >> w;) b.command.push_back(w);
    b.config = c.at("config").get<std::string>();
    if (c.contains("args")) b.args = c.at("args").get<std::vector<std::string>>();
    b.expect = c.at("expect").get<std::vector<std::string>>();
    out.push_back(std::move(b));
  }
  return out;
}

struct Exit : test::ChildExit {
  std::string err;
};

// build/drft run in `work_dir`, stdout / stderr to files there.
Exit run_cli(const std::vector<std::string>& args, const std::string& work_dir, int timeout_s = 300) {
  const std::string err_log = work_dir + "/stderr.log";
  Exit e;
  static_cast<test::ChildExit&>(e) =
      test::wait_child(test::spawn_drft(args, {work_dir + "/stdout.log", err_log, work_dir}), timeout_s);
  e.err = test::slurp(err_log);
  return e;
}

// Every regular file under `dir` (recursively), relative names.
std::vector<std::string> files_under(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return out;
  if (!fs::is_directory(dir, ec)) return {"."};  // an output file (calibrate's -o) written in place
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  }
  return out;
}

bool command_available(const std::vector<std::string>& command) {
  static std::map<std::string, bool> cache;
  const std::string key = command.front();
  const auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const std::string dir = std::string(DRFT_BUILD_DIR) + "/test-out/bad_input";
  fs::create_directories(dir);
  const Exit e = run_cli({key, "--help"}, dir, 60);
  return cache[key] = e.exited && e.code == 0;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ExitsTwoNamesPathAndRuleWritesNothing) {
  const BadCase& c = GetParam();
  if (!command_available(c.command)) GTEST_SKIP() << "drft " << c.command.front() << " is not built yet";
  const std::string work = std::string(DRFT_BUILD_DIR) + "/test-out/bad_input/" + c.name;
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string out = work + "/out";

  std::vector<std::string> pre_existing;
  std::string checkpoint;  // content of a checkpoint placed in the output directory first
  if (c.name == "map_checkpoint_of_other_map") {  // a checkpoint left by another map configuration
    checkpoint = "drft-map-checkpoint v1 0123456789abcdef\n";
  } else if (c.name == "map_checkpoint_too_large") {  // larger than any checkpoint of this map
    checkpoint = "drft-map-checkpoint v1 0123456789abcdef\n" + std::string(1 << 20, 'x') + "\n";
  }
  if (!checkpoint.empty()) {
    fs::create_directories(out);
    std::ofstream(out + "/map.checkpoint") << checkpoint;
    pre_existing.push_back("map.checkpoint");
  }

  std::vector<std::string> args = c.command;
  args.push_back(kCorpusDir + "/" + c.config);
  args.insert(args.end(), {"-o", out, "-q"});
  for (std::string a : c.args) {  // "{out}" stands for the output path (calibrate: --work {out}/work)
    for (std::size_t p = a.find("{out}"); p != std::string::npos; p = a.find("{out}")) a.replace(p, 5, out);
    args.push_back(a);
  }
  const Exit e = run_cli(args, work);

  ASSERT_FALSE(e.timed_out) << c.name << ": no exit within the time limit\n" << e.err;
  ASSERT_TRUE(e.exited) << c.name << ": killed by signal " << e.signal << "\n" << e.err;
  EXPECT_EQ(e.code, 2) << c.name << ": stderr:\n" << e.err;
  for (const auto& s : c.expect) {
    EXPECT_NE(e.err.find(s), std::string::npos) << c.name << ": stderr lacks \"" << s << "\":\n" << e.err;
  }
  EXPECT_EQ(e.err.find("internal"), std::string::npos) << e.err;
  EXPECT_EQ(e.err.find("Sanitizer"), std::string::npos) << e.err;
  EXPECT_EQ(e.err.find("runtime error:"), std::string::npos) << e.err;
  // Exactly one "error:" line: the message, nothing else.
  EXPECT_EQ(e.err.rfind("error: ", 0), 0u) << e.err;
  EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << e.err;

  EXPECT_EQ(files_under(out), pre_existing) << c.name << ": files left in the output directory";
  for (const auto& f : files_under(work)) {  // nothing written next to the logs either (no core, no stray output)
    EXPECT_TRUE(f == "stdout.log" || f == "stderr.log" || f.rfind("out/", 0) == 0) << f;
  }
  if (!checkpoint.empty()) {
    EXPECT_EQ(test::slurp(out + "/map.checkpoint"), checkpoint);
  }
}

std::string case_name(const ::testing::TestParamInfo<BadCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(load_cases()), case_name);

TEST(BadInputCorpus, ManifestCoversEveryCommandWithEnoughCases) {
  const auto cases = load_cases();
  ASSERT_GE(cases.size(), 30u);
  std::set<std::string> names, commands;
  for (const auto& c : cases) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate case " << c.name;
    std::string cmd;
    for (const auto& w : c.command) cmd += (cmd.empty() ? "" : " ") + w;
    commands.insert(cmd);
    EXPECT_FALSE(c.expect.empty()) << c.name;
    if (c.name != "run_config_missing") {
      EXPECT_TRUE(fs::is_regular_file(kCorpusDir + "/" + c.config)) << c.name << ": " << c.config;
    }
  }
  for (const char* cmd : {"run", "map", "dem bed", "dem impact", "dem intrude", "calibrate"}) {
    EXPECT_TRUE(commands.count(cmd)) << "no bad-input case for drft " << cmd;
  }
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(kCorpusDir)) files += e.path().filename() != "cases.json";
  EXPECT_GE(files, 30u);
}

}  // namespace
}  // namespace drft
