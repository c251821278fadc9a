#include "drft/solver/map_output.hpp"

#include "drft/common/metadata.hpp"
#include "drft/solver/impact_config.hpp"

namespace drft {

namespace {

nlohmann::json grid_json(const MapSpec& spec, const MapGrid& grid) {
  nlohmann::json g = {
      {"froude", {{"min", spec.froude.min}, {"max", spec.froude.max}, {"count", spec.froude.count}}},
      {"angle_deg", {{"min", spec.angle_deg.min}, {"max", spec.angle_deg.max}, {"count", spec.angle_deg.count}}},
      {"gravities_mps2", spec.gravities_mps2},
      {"gravity_labels", spec.gravity_labels},
      {"cells_per_gravity", grid.cells_per_gravity()},
      {"cells", grid.size()},
      {"row_order", "gravity, then angle, then froude (froude varies fastest)"},
      {"refine", {{"mode", to_string(spec.refine.mode)}, {"coarse_step", spec.refine.coarse_step}}}};
  if (spec.speed_reference_gravity_mps2 > 0) {
    g["speed_mps"] = {{"min", spec.speed_mps.min},
                      {"max", spec.speed_mps.max},
                      {"count", spec.speed_mps.count},
                      {"reference_gravity_mps2", spec.speed_reference_gravity_mps2}};
  }
  return g;
}

// A generic map: the axes with their units; the Fr-and-angle statistics do not apply.
void make_generic(const MapSpec& spec, nlohmann::json& j) {
  nlohmann::json& g = j["grid"];
  g.erase("froude");
  g.erase("angle_deg");
  g["axes"] = map_axes_to_json(spec)["axes"];
  g["row_order"] = "gravity, then axes[1] (" + spec.generic[1].key + "), then axes[0] (" + spec.generic[0].key +
                   ", varies fastest)";
  g["explorer_page"] = "not written: map.html and map_trajectories.json show Fr x angle maps only";
  for (nlohmann::json& panel : j["gravities"]) {
    panel.erase("intercepts");
    panel.erase("centroids");
    panel["note"] = "intercepts and centroids are for Fr x angle maps; not computed over generic axes";
  }
  j["cross_gravity_agreement"]["note"] =
      "cells equal at the same axis values in every gravity panel; a Froude collapse only when every other "
      "input is Froude-scaled (launch.froude, not launch.speed_mps)";
}

nlohmann::json counts_json(const MapGrid& grid, const MapResult& r) {
  const double cells = static_cast<double>(grid.size());
  return {{"cells", grid.size()},
          {"impacts_solved", r.impacts()},
          {"impacts_solved_this_run", r.solved_this_run},
          {"impacts_from_checkpoint", r.from_checkpoint},
          {"solved_fraction", cells > 0 ? static_cast<double>(r.impacts()) / cells : 0.0},
          {"inferred", r.inferred},
          {"failed", r.failed},
          {"unresolved", r.unresolved},
          {"refinement_levels", r.levels}};
}

nlohmann::json timings_json(const MapResult& r, const MapRunInfo& info) {
  const double workers = static_cast<double>(info.threads * info.ranks);
  const double n = static_cast<double>(r.solved_this_run);
  return {{"wall_seconds", r.wall_seconds},
          {"solve_seconds_sum", r.solve_seconds},
          {"threads_per_rank", info.threads},
          {"ranks", info.ranks},
          {"impacts_per_second", r.wall_seconds > 0 ? n / r.wall_seconds : 0.0},
          {"impacts_per_second_per_worker", r.wall_seconds > 0 ? n / r.wall_seconds / workers : 0.0},
          {"mean_solve_ms", n > 0 ? 1e3 * r.solve_seconds / n : 0.0},
          {"resumed", info.resumed}};
}

}  // namespace

nlohmann::json map_summary_json(const MapSpec& spec, const MapGrid& grid, const MapResult& result,
                                const MapStats& stats, const MapRunInfo& info) {
  nlohmann::json j = map_stats_to_json(stats, spec.gravity_labels);
  j["grid"] = grid_json(spec, grid);
  j["counts"] = counts_json(grid, result);
  j["timings"] = timings_json(result, info);
  j["projectile_mass"] = projectile_mass_json(spec.base.projectile, spec.base.medium);
  j["medium_file"] = medium_file_json(spec.base.medium);
  j["config"] = map_spec_to_json(spec);
  if (spec.is_generic()) make_generic(spec, j);
  j["metadata"] = run_metadata();
  return j;
}

}  // namespace drft
