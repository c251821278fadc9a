#include "drft/solver/map_cells.hpp"

#include <cmath>
#include <memory>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/solver/map_evaluator.hpp"

namespace drft {

namespace {

// The value as --set would take it: an integral value as an integer (so integer keys accept it),
// any other as the shortest text that reads back to the same double.
std::string value_text(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return Json(static_cast<long long>(v)).dump();
  return Json(v).dump();
}

std::string cell_name(const MapSpec& spec, std::size_t g, double x, double y) {
  return spec.generic[0].key + " = " + value_text(x) + ", " + spec.generic[1].key + " = " + value_text(y) +
         ", gravity " + spec.gravity_values[g].dump();
}

}  // namespace

Json generic_cell_config(const MapSpec& spec, std::size_t gravity_index, double x, double y) {
  Json cell = spec.cell_base;
  cell["gravity"] = spec.gravity_values[gravity_index];
  apply_override(cell, spec.generic[0].key + "=" + value_text(x));
  apply_override(cell, spec.generic[1].key + "=" + value_text(y));
  return cell;
}

ImpactSpec generic_cell_spec(const MapSpec& spec, std::size_t gravity_index, double x, double y) {
  ImpactSpec s = read_impact_config(generic_cell_config(spec, gravity_index, x, y), spec.config_dir);
  s.output.trajectory = false;
  return s;
}

void check_generic_cells(const MapSpec& spec) {
  const AxisSpec& ax = spec.generic[0].range;
  const AxisSpec& ay = spec.generic[1].range;
  for (std::size_t g = 0; g < spec.gravity_values.size(); ++g) {
    for (double x : {ax.min, ax.max}) {
      for (double y : {ay.min, ay.max}) {
        try {
          generic_cell_spec(spec, g, x, y);
        } catch (const ConfigError& e) {
          throw ConfigError(e.path(), "map.axes: the cell " + cell_name(spec, g, x, y) + ": " + e.what());
        }
      }
    }
  }
}

EvaluatorFactory generic_evaluator_factory(const MapSpec& spec) {
  auto shared = std::make_shared<const MapSpec>(spec);
  return [shared]() -> CaseEvaluator {
    return [shared](const MapCase& c) {
      const ImpactSpec s = generic_cell_spec(*shared, c.gravity_index, c.froude, c.angle_deg);
      ImpactSolver solver(s);
      return row_from_result(solver.solve(s.launch));
    };
  };
}

}  // namespace drft
