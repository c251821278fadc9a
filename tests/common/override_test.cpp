// --set overrides that are not text (fuzz_set finding: "launch.angle_deg=30\xF1" became a string that
// the error message could not print, so nlohmann threw type_error 316 and drft exited 3 "internal").
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/work_bounds.hpp"

namespace drft {
namespace {

std::string override_error(const std::string& assignment) {
  Json root = {{"launch", {{"angle_deg", 45}}}};
  try {
    apply_override(root, assignment);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Override, InvalidUtf8IsAConfigErrorThatPrints) {
  EXPECT_EQ(override_error("launch.angle_deg=30\xF1"), "--set launch.angle_deg=30\\xF1: not valid UTF-8 text");
  EXPECT_NE(override_error("launch.\xC0\xAF=1").find("not valid UTF-8"), std::string::npos);  // overlong
  EXPECT_NE(override_error("x=\xED\xA0\x80").find("not valid UTF-8"), std::string::npos);     // surrogate
  EXPECT_NE(override_error("x=\xF4\x90\x80\x80").find("not valid UTF-8"), std::string::npos); // > U+10FFFF
  // A NUL or another control character would truncate or garble the message: refused, shown escaped.
  EXPECT_EQ(override_error(std::string("\0t=1", 4)), "--set \\x00t=1: contains a control character (NUL, newline, tab, ...)");
  EXPECT_NE(override_error("gravity=moon\tx").find("contains a control character"), std::string::npos);
}

TEST(Override, ValidUtf8PassesThrough) {
  EXPECT_EQ(override_error("description=caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"), "");
  EXPECT_EQ(override_error("launch.angle_deg=30"), "");
}

TEST(Override, MessagesNeverThrowOnBadText) {
  EXPECT_NO_THROW((void)json_brief(Json(std::string("30\xF1"))));
}

TEST(WorkBounds, MessageNamesKeyValueCountAndLimit) {
  const DerivedCount d{"output.sample_every_scaled", 1e-9, 1e11, "trajectory rows over t_max_scaled 100", 1e7,
                       "raise output.max_rows or sample less often"};
  EXPECT_EQ(bound_message(d),
            "output.sample_every_scaled = 1e-09: 1e+11 trajectory rows over t_max_scaled 100; at most 1e+07 (raise "
            "output.max_rows or sample less often)");
  EXPECT_THROW(check_bound(d), ConfigError);
  DerivedCount nan = d;
  nan.count = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(check_bound(nan), ConfigError);  // a NaN count never passes
  DerivedCount ok = d;
  ok.count = 1e7;
  EXPECT_NO_THROW(check_bound(ok));
}

}  // namespace
}  // namespace drft
