// The one outcome vocabulary: written names, and the old spellings accepted on input.
#include <gtest/gtest.h>

#include "drft/common/outcome.hpp"

namespace drft {
namespace {

TEST(Outcome, WrittenNamesAreTheDocumentedVocabulary) {
  EXPECT_EQ(to_string(Outcome::Ricochet), "ricochet");
  EXPECT_EQ(to_string(Outcome::RollOut), "roll_out");
  EXPECT_EQ(to_string(Outcome::FullStop), "full_stop");
  EXPECT_EQ(to_string(Outcome::Unresolved), "unresolved");
}

TEST(Outcome, EveryNameParsesBackToItsOutcome) {
  for (int k = 0; k < kOutcomeCount; ++k) {
    const auto o = static_cast<Outcome>(k);
    EXPECT_EQ(parse_outcome(to_string(o)), o) << to_string(o);
  }
}

TEST(Outcome, OldSpellingsAreAcceptedOnInput) {
  EXPECT_EQ(parse_outcome("roll-out"), Outcome::RollOut);
  EXPECT_EQ(parse_outcome("full-stop"), Outcome::FullStop);
  EXPECT_EQ(parse_outcome("Full_Stop"), Outcome::FullStop);
  EXPECT_EQ(parse_outcome("rollout"), Outcome::RollOut);
  EXPECT_FALSE(parse_outcome("mixed").has_value());
  EXPECT_FALSE(parse_outcome("").has_value());
  EXPECT_FALSE(parse_outcome("roll out stop").has_value());
}

}  // namespace
}  // namespace drft
