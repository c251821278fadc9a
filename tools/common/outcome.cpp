#include "drft/common/outcome.hpp"

#include <cctype>

namespace drft {

std::string to_string(Outcome o) {
  switch (o) {
    case Outcome::Ricochet: return "ricochet";
    case Outcome::RollOut: return "roll_out";
    case Outcome::FullStop: return "full_stop";
    case Outcome::Unresolved: return "unresolved";
  }
  return "unresolved";
}

std::optional<Outcome> parse_outcome(std::string_view name) {
  std::string key;  // lower case, '-' and '_' dropped: "roll-out" = "roll_out" = "rollout"
  for (const char ch : name) {
    if (ch == '-' || ch == '_') continue;
    key += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  if (key == "ricochet") return Outcome::Ricochet;
  if (key == "rollout") return Outcome::RollOut;
  if (key == "fullstop") return Outcome::FullStop;
  if (key == "unresolved") return Outcome::Unresolved;
  return std::nullopt;
}

}  // namespace drft
