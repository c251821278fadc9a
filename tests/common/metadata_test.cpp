// Version metadata: the git hash recorded in outputs is the commit the sources were built from
// (asked of git itself), not a hash frozen when cmake last configured the build tree.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "drft/common/metadata.hpp"

namespace {

// `git rev-parse --short=12 HEAD` in the source tree; empty outside a git checkout.
std::string head_of_source_tree() {
  const std::string cmd = std::string("git -C '") + DRFT_SOURCE_DIR + "' rev-parse --short=12 HEAD 2>/dev/null";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return {};
  char buf[64] = {0};
  const bool ok = std::fgets(buf, sizeof buf, p) != nullptr;
  const int status = ::pclose(p);
  std::string s = ok && status == 0 ? buf : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

TEST(Metadata, GitHashIsTheCommitOfTheBuiltSources) {
  const std::string head = head_of_source_tree();
  if (head.empty()) GTEST_SKIP() << "not a git checkout";
  const std::string recorded = drft::run_metadata().at("git_hash").get<std::string>();
  // The build may include uncommitted changes ("-dirty"); the commit itself must match.
  EXPECT_EQ(recorded.substr(0, head.size()), head);
  EXPECT_TRUE(recorded.size() == head.size() || recorded.substr(head.size()) == "-dirty") << recorded;
  EXPECT_NE(drft::version_string().find(recorded), std::string::npos) << drft::version_string();
}

TEST(Metadata, RecordsLibraryVersionsAndCreationTime) {
  const auto m = drft::run_metadata();
  for (const char* key : {"drft_version", "build_type", "compiler", "sundials", "gsl", "eigen", "nlohmann_json"}) {
    ASSERT_TRUE(m.contains(key)) << key;
    EXPECT_FALSE(m.at(key).get<std::string>().empty()) << key;
  }
  const std::string t = m.at("created_utc");
  ASSERT_EQ(t.size(), 20u) << t;  // 2026-12-13T20:17:52Z
  EXPECT_EQ(t[4], '-');
  EXPECT_EQ(t[10], 'T');
  EXPECT_EQ(t.back(), 'Z');
}

}  // namespace
