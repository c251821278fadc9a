// The production case evaluator: one ImpactSolver per worker and gravity.
#pragma once

#include "drft/campaign/map_paths.hpp"
#include "drft/campaign/map_row.hpp"
#include "drft/campaign/map_runner.hpp"
#include "drft/solver/map_spec.hpp"

namespace drft {

// Evaluators that solve each case with the DRFT ImpactSolver (trajectory off). With `paths`, the
// cases of the first gravity that `plan` samples are solved with the trajectory on (sampled every
// kPathSampleScaled) and their reduced paths go to `paths`: the solver works in scaled units, so
// those paths serve every gravity (the map is Froude-exact). The rows are the same either way.
EvaluatorFactory impact_evaluator_factory(const MapSpec& spec, PathStore* paths = nullptr, PathPlan plan = {});

inline constexpr double kPathSampleScaled = 0.05;  // sample spacing of the collected paths / sqrt(R/g)

// The reduced path of a solved impact (centre path; max depth from the result).
CasePath reduced_path(const ImpactResult& r, std::size_t max_points);

// The row of a solved impact (failures of the integrator become status failed).
MapRow row_from_result(const ImpactResult& r);

}  // namespace drft
