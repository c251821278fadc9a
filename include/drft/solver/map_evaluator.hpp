// The production case evaluator: one ImpactSolver per worker and gravity.
#pragma once

#include "drft/solver/map_runner.hpp"
#include "drft/solver/map_spec.hpp"

namespace drft {

// Evaluators that solve each case with the DRFT ImpactSolver (trajectory off).
EvaluatorFactory impact_evaluator_factory(const MapSpec& spec);

// Wrap a factory with the test-only map.debug hooks (injected failures, a delay per case).
// Returns `inner` unchanged when no hook is set.
EvaluatorFactory with_debug_hooks(EvaluatorFactory inner, const MapDebugOptions& debug);

}  // namespace drft
