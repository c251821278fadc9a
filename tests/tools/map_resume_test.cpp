// A map killed with SIGKILL mid-run and finished with --resume gives the same files,
// with no row lost or duplicated.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>


#include "map_cli_util.hpp"
#include "subprocess_util.hpp"

namespace drft {
namespace {

TEST(MapResume, KilledRunFinishesWithResumeAndMatchesACleanRun) {
  const std::string dir = test::scratch_dir("resume");
  nlohmann::json config = test::small_map_config(12, 10);  // 240 cases
  const std::string cfg = test::write_config(dir, config);

  const auto clean = test::run_drft("map " + cfg + " -o " + dir + "/clean --threads 2 -q", dir);
  ASSERT_EQ(clean.code, 0) << clean.err;

  // Slow every case down (test-only hook) so the kill lands mid-map.
  const std::string out = dir + "/killed";
  const pid_t pid = test::spawn_drft({"map", cfg, "-o", out, "--threads", "2", "-q", "--set", "map.debug.delay_ms=20"},
                                    {"/dev/null", dir + "/killed.log", ""});
  ASSERT_GT(pid, 0);
  const std::string checkpoint = out + "/map.checkpoint";
  test::wait_until([&] { return test::checkpoint_rows(checkpoint) >= 40; }, 60);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  ASSERT_EQ(test::wait_child(pid, 60).signal, SIGKILL) << "the map finished before it was killed";
  const std::size_t before = test::checkpoint_rows(checkpoint);
  EXPECT_GE(before, 40u);
  EXPECT_LT(before, 240u);
  EXPECT_FALSE(std::filesystem::exists(out + "/map.csv"));  // never a half-written result

  const auto resumed = test::run_drft("map " + cfg + " -o " + out + " --threads 2 --resume", dir);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(test::slurp(out + "/map.csv"), test::slurp(dir + "/clean/map.csv"));
  EXPECT_EQ(test::slurp(out + "/map.png"), test::slurp(dir + "/clean/map.png"));
  const auto j = nlohmann::json::parse(test::slurp(out + "/map.json"));
  const auto jc = nlohmann::json::parse(test::slurp(dir + "/clean/map.json"));
  EXPECT_GE(j["counts"]["impacts_from_checkpoint"].get<std::size_t>(), before - 1);
  EXPECT_EQ(j["counts"]["impacts_from_checkpoint"].get<std::size_t>() +
                j["counts"]["impacts_solved_this_run"].get<std::size_t>(),
            240u);
  EXPECT_EQ(j["gravities"], jc["gravities"]);
  EXPECT_FALSE(std::filesystem::exists(checkpoint));
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(MapResume, ACheckpointOfAnotherMapIsRefused) {
  const std::string dir = test::scratch_dir("resume_other");
  const std::string cfg = test::write_config(dir, test::small_map_config(4, 3));
  std::filesystem::create_directories(dir + "/out");
  std::ofstream(dir + "/out/map.checkpoint") << "drft-map-checkpoint v1 0123456789abcdef\n";
  const auto r = test::run_drft("map " + cfg + " -o " + dir + "/out --resume -q", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("checkpoint belongs to another map configuration"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace drft
