// Test-only hooks of a campaign (map.debug): injected failures and a delay per case, so tests
// can check failure isolation and kill a run half-way. Documented in docs/maps.md; never used in
// production configs.
#pragma once

#include <array>
#include <vector>

#include "drft/campaign/map_runner.hpp"

namespace drft {

struct MapDebugOptions {
  std::vector<std::array<long, 3>> fail_cells;  // [gravity index, angle index, froude index]: case throws
  double delay_ms = 0;                          // sleep before each case (lets tests kill a run mid-way)
};

// Wrap a factory with the hooks. Returns `inner` unchanged when no hook is set.
EvaluatorFactory with_debug_hooks(EvaluatorFactory inner, const MapDebugOptions& debug);

}  // namespace drft
