// libFuzzer target: map checkpoint text -> the checkpoint reader (drft map / drft dem map --resume).
// The header's fingerprint is taken from the input itself so the reader goes on to the case lines.
// The only exception it may throw is ConfigError (a foreign header); every row it returns must be
// for a cell inside the grid and must survive a write-read round trip unchanged in its fields.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "drft/campaign/map_checkpoint.hpp"
#include "drft/campaign/map_row.hpp"
#include "drft/common/error.hpp"

namespace {

constexpr drft::CellIndex kGridSize = 1000000;
const std::string kMagic = "drft-map-checkpoint v1 ";

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void check_round_trip(drft::CellIndex cell, const drft::MapRow& row) {
  drft::CellIndex cell2 = 0;
  drft::MapRow back;
  std::string line = drft::checkpoint_line(cell, row);
  line.pop_back();  // the reader strips the '\n' before parsing a line
  if (!drft::parse_checkpoint_line(line, cell2, back)) __builtin_trap();
  if (cell2 != cell || back.outcome != row.outcome || back.status != row.status || back.steps != row.steps ||
      !same(back.max_depth_over_radius, row.max_depth_over_radius) || !same(back.end_time_scaled, row.end_time_scaled)) {
    __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t nl = text.find('\n');
  const std::string header = text.substr(0, nl);
  const std::string fingerprint = header.rfind(kMagic, 0) == 0 ? header.substr(kMagic.size()) : "0000000000000000";
  try {
    drft::check_checkpoint_size("fuzz.checkpoint", static_cast<double>(size), kGridSize);
    const drft::RowStore rows = drft::parse_checkpoint(text, "fuzz.checkpoint", fingerprint, kGridSize);
    for (const auto& kv : rows) {
      if (kv.first >= kGridSize) __builtin_trap();
      check_round_trip(kv.first, kv.second);
    }
  } catch (const drft::ConfigError& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
  }
  return 0;
}
