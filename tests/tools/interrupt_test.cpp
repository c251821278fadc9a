// SIGINT during `drft map` stops cleanly (exit 130, checkpoint kept, no half-written output) and
// `--resume` finishes with the same files as an uninterrupted run; SIGINT during `drft dem impact`
// stops cleanly too (exit 130, no summary, no temporary file): `drft dem intrude` here.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "cli_interrupt.hpp"
#include "drft/common/cancel.hpp"
#include "map_cli_util.hpp"
#include "subprocess_util.hpp"

namespace drft {
namespace {

namespace fs = std::filesystem;

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  return test::spawn_drft(args, {log, log, ""});
}

// The exit status, with a deadline (SIGKILL and fail when it passes).
int wait_exit(pid_t pid, int timeout_s) {
  const test::ChildExit e = test::wait_child(pid, timeout_s);
  if (e.timed_out) ADD_FAILURE() << "no exit within " << timeout_s << " s after SIGINT";
  EXPECT_TRUE(e.exited) << "killed by signal " << e.signal;
  return e.code;
}

void expect_no_temporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(Interrupt, SigintStopsTheMapKeepsTheCheckpointAndResumeFinishesIt) {
  const std::string dir = test::scratch_dir("interrupt");
  const nlohmann::json config = test::small_map_config(12, 10);  // 240 cases
  const std::string cfg = test::write_config(dir, config);
  const auto clean = test::run_drft("map " + cfg + " -o " + dir + "/clean --threads 2 -q", dir);
  ASSERT_EQ(clean.code, 0) << clean.err;

  // Slow every case down (test-only hook) so the signal lands mid-map.
  const std::string out = dir + "/interrupted";
  const pid_t pid = spawn({"map", cfg, "-o", out, "--threads", "2", "-q", "--set", "map.debug.delay_ms=20"},
                          dir + "/interrupted.log");
  ASSERT_GT(pid, 0);
  const std::string checkpoint = out + "/map.checkpoint";
  test::wait_until([&] { return test::checkpoint_rows(checkpoint) >= 40; }, 120);
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const int code = wait_exit(pid, 60);
  const std::string log = test::slurp(dir + "/interrupted.log");
  ASSERT_EQ(code, kExitInterrupted) << log;
  EXPECT_NE(log.find("interrupted by SIGINT"), std::string::npos) << log;
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  const std::size_t kept = test::checkpoint_rows(checkpoint);
  EXPECT_GE(kept, 40u);
  EXPECT_LT(kept, 240u);
  for (const char* f : {"map.csv", "map.json", "map.png", "map.svg"}) {
    EXPECT_FALSE(fs::exists(out + "/" + f)) << f << " written by an interrupted map";
  }
  expect_no_temporaries(out);
  // Every checkpoint line is complete: a clean stop, not a kill mid-write.
  const std::string text = test::slurp(checkpoint);
  EXPECT_EQ(text.back(), '\n');

  const auto resumed = test::run_drft("map " + cfg + " -o " + out + " --threads 2 --resume -q", dir);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(test::slurp(out + "/map.csv"), test::slurp(dir + "/clean/map.csv"));
  EXPECT_EQ(test::slurp(out + "/map.png"), test::slurp(dir + "/clean/map.png"));
  const auto j = nlohmann::json::parse(test::slurp(out + "/map.json"));
  const auto jc = nlohmann::json::parse(test::slurp(dir + "/clean/map.json"));
  EXPECT_EQ(j["counts"]["impacts_from_checkpoint"].get<std::size_t>(), kept);
  EXPECT_EQ(j["counts"]["impacts_from_checkpoint"].get<std::size_t>() +
                j["counts"]["impacts_solved_this_run"].get<std::size_t>(),
            240u);
  EXPECT_EQ(j["gravities"], jc["gravities"]);
  EXPECT_FALSE(fs::exists(checkpoint));
  expect_no_temporaries(out);
}

TEST(Interrupt, SigintStopsADemIntrusionWithoutPartialOutputs) {
  const std::string dir = test::scratch_dir("interrupt_dem");
  const std::string src = DRFT_SOURCE_DIR;
  nlohmann::json cfg = nlohmann::json::parse(test::slurp(src + "/data/configs/dem_intrude.json"));
  cfg["bed"] = src + "/data/beds/dem_small.bed";
  // A slow, long push (a fixed number of steps, several seconds of wall time): the signal lands mid-run.
  cfg["plate"]["speed_mps"] = 0.01;
  cfg["plate"]["travel_m"] = 0.03;
  const std::string path = test::write_config(dir, cfg);
  const std::string out = dir + "/out";
  const pid_t pid = spawn({"dem", "intrude", path, "-o", out, "-q"}, dir + "/dem.log");
  ASSERT_GT(pid, 0);
  // Wait until the bed is loaded and the run has started (the output directory appears just before).
  test::wait_until([&] { return fs::exists(out); }, 120);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const int code = wait_exit(pid, 60);
  const std::string log = test::slurp(dir + "/dem.log");
  ASSERT_EQ(code, kExitInterrupted) << log;
  EXPECT_NE(log.find("interrupted by SIGINT"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
  EXPECT_FALSE(fs::exists(out + "/force_log.csv"));
  expect_no_temporaries(out);
}

TEST(Interrupt, FlagAndScope) {
  using namespace drft::cli;
  cli_cancel_token().clear();
  EXPECT_FALSE(interrupted());
  EXPECT_NO_THROW(throw_if_interrupted("x"));
  {
    const InterruptScope scope;
    ASSERT_EQ(::raise(SIGINT), 0);  // handled: requests the CLI's token, the test keeps running
    EXPECT_TRUE(interrupted());
    EXPECT_EQ(interrupt_signal(), SIGINT);
    EXPECT_THROW(throw_if_interrupted("map"), InterruptedError);
  }
  cli_cancel_token().clear();
  EXPECT_FALSE(interrupted());
}

// A job's own token: independent of the CLI's, null never cancels, the message names the cause.
TEST(Interrupt, TokenOfAJob) {
  EXPECT_NO_THROW(throw_if_cancelled(nullptr, "x"));
  CancelToken token;
  EXPECT_FALSE(cancelled(&token));
  token.request();
  EXPECT_TRUE(cancelled(&token));
  EXPECT_FALSE(cli::interrupted());
  try {
    throw_if_cancelled(&token, "map");
    ADD_FAILURE() << "no throw";
  } catch (const InterruptedError& e) {
    EXPECT_STREQ(e.what(), "interrupted by cancelled (map)");
  }
  token.clear();
  EXPECT_FALSE(cancelled(&token));
}

}  // namespace
}  // namespace drft
