#include "drft/campaign/map_debug.hpp"

#include <chrono>
#include <set>
#include <thread>

#include "drft/common/error.hpp"

namespace drft {

EvaluatorFactory with_debug_hooks(EvaluatorFactory inner, const MapDebugOptions& debug) {
  if (debug.fail_cells.empty() && debug.delay_ms <= 0) return inner;
  const std::set<std::array<long, 3>> fail(debug.fail_cells.begin(), debug.fail_cells.end());
  const double delay_ms = debug.delay_ms;
  return [inner, fail, delay_ms]() -> CaseEvaluator {
    CaseEvaluator eval = inner();
    return [eval, fail, delay_ms](const MapCase& c) {
      if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(delay_ms));
      const std::array<long, 3> key{static_cast<long>(c.gravity_index), static_cast<long>(c.angle_index),
                                    static_cast<long>(c.froude_index)};
      if (fail.count(key) != 0) throw SolverError("injected failure (map.debug.fail_cells)");
      return eval(c);
    };
  };
}

}  // namespace drft
