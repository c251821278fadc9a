// Synthetic case evaluators for map tests: outcomes from a formula or a table, no solver.
#pragma once

#include <functional>
#include <stdexcept>
#include <vector>

#include "drft/campaign/map_runner.hpp"

namespace drft::test {

// Every worker gets the same pure function of the case.
inline EvaluatorFactory factory_of(std::function<MapRow(const MapCase&)> f) {
  return [f]() -> CaseEvaluator { return f; };
}

inline MapRow ok_row(Outcome o, double depth = 1.0, double end = 2.0, long steps = 10) {
  MapRow r;
  r.outcome = o;
  r.status = RowStatus::Ok;
  r.max_depth_over_radius = depth;
  r.end_time_scaled = end;
  r.steps = steps;
  return r;
}

// Paper-like layout in (Fr, angle): ricochet lower right, full-stop upper left, roll-out between.
inline Outcome layout_outcome(double fr, double angle_deg) {
  const double ricochet_edge = 20.0 + 1.2 * fr;  // ricochet below this angle
  if (angle_deg < ricochet_edge && fr > 6.0) return Outcome::Ricochet;
  if (angle_deg < 30.0 + 0.9 * fr) return Outcome::RollOut;
  return Outcome::FullStop;
}

inline MapRow layout_row(const MapCase& c) {
  return ok_row(layout_outcome(c.froude, c.angle_deg), 0.1 * c.froude, c.angle_deg, static_cast<long>(c.cell));
}

}  // namespace drft::test
