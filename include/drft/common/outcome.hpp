// The outcome vocabulary shared by every command and file (run, map, dem impact, dem map,
// CSV, JSON): ricochet, roll_out, full_stop, unresolved. Old spellings ("roll-out",
// "full-stop") are accepted on input and never written.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace drft {

enum class Outcome : std::uint8_t { Ricochet = 0, RollOut = 1, FullStop = 2, Unresolved = 3 };
inline constexpr int kOutcomeCount = 4;

// "ricochet", "roll_out", "full_stop", "unresolved".
std::string to_string(Outcome o);
// The name of an outcome in any accepted spelling (also "roll-out", "full-stop", "rollout",
// "fullstop", any case); nullopt when it names none.
std::optional<Outcome> parse_outcome(std::string_view name);

}  // namespace drft
