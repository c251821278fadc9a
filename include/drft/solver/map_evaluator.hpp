// The production case evaluator: one ImpactSolver per worker and gravity.
#pragma once

#include "drft/campaign/map_row.hpp"
#include "drft/campaign/map_runner.hpp"
#include "drft/solver/map_spec.hpp"

namespace drft {

// Evaluators that solve each case with the DRFT ImpactSolver (trajectory off).
EvaluatorFactory impact_evaluator_factory(const MapSpec& spec);

// The row of a solved impact (failures of the integrator become status failed).
MapRow row_from_result(const ImpactResult& r);

}  // namespace drft
