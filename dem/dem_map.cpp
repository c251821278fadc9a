#include "drft/dem/dem_map.hpp"

#include <algorithm>
#include <numeric>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "drft/common/atomic_file.hpp"
#include "drft/common/cancel.hpp"
#include "drft/common/metadata.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/dem_output.hpp"

namespace drft::dem {

MapGrid dem_case_grid(const DemMapSpec& spec) {
  return MapGrid(spec.gravities_mps2, axis_values(spec.froude), axis_values(spec.angle_deg),
                 static_cast<std::size_t>(spec.positions));
}

MapGrid dem_cell_grid(const DemMapSpec& spec) { return map_grid(spec); }

double repeat_launch_x_m(const DemMapSpec& spec, const Bed& bed, std::size_t repeat) {
  const double d_mean = 2.0 * bed.grains.mean_radius();
  return launch_x_m(bed, spec.impact) + static_cast<double>(repeat) * spec.position_spacing_grain_diameters * d_mean;
}

namespace {

std::string gravity_name(const DemMapSpec& spec, std::size_t g) {
  if (!spec.gravity_labels[g].empty()) return spec.gravity_labels[g];
  char buf[32];
  std::snprintf(buf, sizeof buf, "g%.6g", spec.gravities_mps2[g]);
  return buf;
}

}  // namespace

ImpactSpec dem_case_impact(const DemMapSpec& spec, const Bed& bed, const MapCase& c) {
  ImpactSpec s = spec.impact;
  s.launch.froude = c.froude;
  s.launch.speed_mps.reset();
  s.launch.angle_rad = deg_to_rad(c.angle_deg);
  s.launch.x_m = repeat_launch_x_m(spec, bed, c.repeat);
  return s;
}

MapRow dem_map_row(const ImpactResult& r) {
  const double R = r.radius_m, ts = time_scale(r.gravity_mps2, R), vs = velocity_scale(r.gravity_mps2, R);
  MapRow row;
  row.outcome = r.outcome;
  row.status = r.outcome == Outcome::Unresolved ? RowStatus::Unresolved : RowStatus::Ok;
  if (r.outcome == Outcome::Unresolved) row.reason = r.reason;
  row.max_depth_over_radius = r.max_depth_m / R;
  row.end_time_scaled = r.end_time_s / ts;
  row.steps = static_cast<long>(r.steps);
  row.wall_seconds = r.wall_seconds;
  row.final_depth_over_radius = r.final_depth_m / R;
  row.travel_over_radius = (r.final_x_m - r.x_at_max_depth_m) / R;
  if (r.outcome == Outcome::Ricochet) {
    row.exit_froude = r.exit_speed_mps / vs;
    row.exit_angle_deg = r.exit_angle_deg;
  }
  return row;
}

namespace {

struct MapCaseRunner {
  DemMapSpec spec;
  GravityBeds beds;
  ContactLaw law;
  std::string cases_dir;
  const CancelToken* cancel = nullptr;

  MapRow operator()(const MapCase& c) const {
    const Bed& bed = *beds.beds[c.gravity_index];
    const ImpactSpec s = dem_case_impact(spec, bed, c);
    ImpactCallbacks cb;
    cb.progress = [this](double, double) { throw_if_cancelled(cancel, "DEM map case stopped"); };
    const ImpactResult r = run_impact(bed, law, s, cb);
    const std::string dir = cases_dir + "/" + case_directory_name(spec, c);
    ensure_directory(dir);
    if (spec.case_trajectories) write_trajectory_csv(dir + "/trajectory.csv", r);
    nlohmann::json summary = {{"command", "dem map"}};
    summary.update(impact_result_json(r, bed.grains.size()));
    summary["case"] = {{"gravity_index", c.gravity_index}, {"angle_index", c.angle_index},
                       {"froude_index", c.froude_index}, {"position", c.repeat},
                       {"gravity_mps2", c.gravity_mps2}, {"froude", c.froude},
                       {"angle_deg", c.angle_deg}, {"launch_x_m", *s.launch.x_m}};
    summary["metadata"] = run_metadata();
    write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
    return dem_map_row(r);
  }
};

}  // namespace

std::string case_directory_name(const DemMapSpec& spec, const MapCase& c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s/a%05.2f_fr%06.3f_p%zu", gravity_name(spec, c.gravity_index).c_str(), c.angle_deg,
                c.froude, c.repeat);
  return buf;
}

EvaluatorFactory dem_map_evaluator_factory(const DemMapSpec& spec, const GravityBeds& beds,
                                           const std::string& cases_dir, const CancelToken* cancel) {
  auto runner =
      std::make_shared<const MapCaseRunner>(MapCaseRunner{spec, beds, make_contact_law(spec.contact), cases_dir, cancel});
  return [runner]() -> CaseEvaluator {
    return [runner](const MapCase& c) { return (*runner)(c); };
  };
}

std::vector<CellCode> combine_case_codes(const MapGrid& case_grid, const std::vector<CellCode>& case_codes) {
  const std::size_t n = case_grid.repeats();
  std::vector<CellCode> cells(case_codes.size() / n);
  for (std::size_t k = 0; k < cells.size(); ++k) cells[k] = combine_repeats(&case_codes[k * n], n);
  return cells;
}

namespace {

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  const auto hi = std::lower_bound(t.begin(), t.end(), at);
  if (hi == t.begin()) return y.front();
  if (hi == t.end()) return y.back();
  const std::size_t k = static_cast<std::size_t>(hi - t.begin());
  const double w = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

// Largest |dx| and |dz| over the common window, in units of D = 2R (the paths are in units of R).
std::array<double, 2> path_difference(const ScaledPath& a, const ScaledPath& b) {
  const double end = std::min(a.t_scaled.back(), b.t_scaled.back());
  std::array<double, 2> worst{0.0, 0.0};
  for (std::size_t k = 0; k < a.t_scaled.size() && a.t_scaled[k] <= end; ++k) {
    const double t = a.t_scaled[k];
    worst[0] = std::max(worst[0], std::fabs(a.x_over_radius[k] - interpolate(b.t_scaled, b.x_over_radius, t)) / 2.0);
    worst[1] = std::max(worst[1], std::fabs(a.z_over_radius[k] - interpolate(b.t_scaled, b.z_over_radius, t)) / 2.0);
  }
  return worst;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

nlohmann::json trajectory_collapse_json(const DemMapSpec& spec, const MapGrid& grid, const std::string& cases_dir) {
  nlohmann::json out = nlohmann::json::array();
  if (!spec.case_trajectories) return out;
  const std::size_t per_g = grid.cells_per_gravity() * grid.repeats();
  for (std::size_t g = 1; g < grid.n_gravity(); ++g) {
    std::vector<double> dx, dz;
    for (CellIndex k = 0; k < per_g; ++k) {
      const ScaledPath a = read_scaled_path(cases_dir + "/" + case_directory_name(spec, grid.at(k)) + "/trajectory.csv");
      const ScaledPath b =
          read_scaled_path(cases_dir + "/" + case_directory_name(spec, grid.at(g * per_g + k)) + "/trajectory.csv");
      if (a.t_scaled.size() < 2 || b.t_scaled.size() < 2) continue;
      const auto d = path_difference(a, b);
      dx.push_back(d[0]);
      dz.push_back(d[1]);
    }
    const auto worst = [](const std::vector<double>& v) { return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end()); };
    out.push_back({{"gravity_a", spec.gravities_mps2[0]},
                   {"gravity_b", spec.gravities_mps2[g]},
                   {"cases", dx.size()},
                   {"max_abs_dx_over_diameter", {{"median", median(dx)}, {"worst", worst(dx)}}},
                   {"max_abs_dz_over_diameter", {{"median", median(dz)}, {"worst", worst(dz)}}},
                   {"definition", "per case (cell and position), the largest |x_b - x_a| and |z_b - z_a| over the "
                                  "common scaled-time window, divided by the projectile diameter D = 2R"}});
  }
  return out;
}

namespace {

bool decided(CellCode c) { return c == CellCode::Ricochet || c == CellCode::RollOut || c == CellCode::FullStop; }

nlohmann::json grid_json(const DemMapSpec& spec, const MapGrid& cases) {
  nlohmann::json speeds = nlohmann::json::array();
  for (double g : spec.gravities_mps2) {
    nlohmann::json v = nlohmann::json::array();
    for (double fr : cases.froude()) v.push_back(speed_from_froude(fr, g, spec.impact.projectile.radius_m));
    speeds.push_back(v);
  }
  return {{"froude", cases.froude()},
          {"angle_deg", cases.angle_deg()},
          {"speed_mps", speeds},
          {"gravities_mps2", spec.gravities_mps2},
          {"gravity_labels", spec.gravity_labels},
          {"positions", spec.positions},
          {"position_spacing_grain_diameters", spec.position_spacing_grain_diameters},
          {"cells_per_gravity", cases.cells_per_gravity()},
          {"cases", cases.size()},
          {"row_order", "gravity, then angle, then froude, then position (position varies fastest)"}};
}

// Fraction of cells whose positions agree, per gravity.
nlohmann::json position_agreement_json(const MapGrid& cases, const std::vector<CellCode>& codes) {
  nlohmann::json out = nlohmann::json::array();
  const std::size_t n = cases.repeats(), per_g = cases.cells_per_gravity();
  for (std::size_t g = 0; g < cases.n_gravity(); ++g) {
    std::size_t same = 0;
    for (std::size_t k = 0; k < per_g; ++k) {
      const CellCode* c = &codes[(g * per_g + k) * n];
      same += std::all_of(c, c + n, [&](CellCode x) { return x == c[0]; }) ? 1 : 0;
    }
    out.push_back({{"gravity_mps2", cases.gravities()[g]}, {"cells", per_g}, {"positions_agree", same},
                   {"fraction", per_g > 0 ? static_cast<double>(same) / static_cast<double>(per_g) : 0.0}});
  }
  return out;
}

// Cross-gravity agreement over the cells decided (ricochet, roll_out, full_stop) at both gravities.
nlohmann::json decided_agreement_json(const MapGrid& cells, const std::vector<CellCode>& codes) {
  nlohmann::json out = nlohmann::json::array();
  const std::size_t per_g = cells.cells_per_gravity();
  for (std::size_t a = 0; a < cells.n_gravity(); ++a) {
    for (std::size_t b = a + 1; b < cells.n_gravity(); ++b) {
      std::size_t both = 0, same = 0;
      for (std::size_t k = 0; k < per_g; ++k) {
        const CellCode ca = codes[a * per_g + k], cb = codes[b * per_g + k];
        if (!decided(ca) || !decided(cb)) continue;
        ++both;
        same += ca == cb ? 1 : 0;
      }
      out.push_back({{"a", a}, {"b", b}, {"cells_decided_at_both", both}, {"agree", same},
                     {"agreement", both > 0 ? static_cast<double>(same) / static_cast<double>(both) : std::nan("")}});
    }
  }
  return out;
}

// CPU time and integrated grain-steps of a case, from its summary.json (zeros when absent).
std::array<double, 2> case_cpu_and_integrated(const std::string& summary_path) {
  try {
    std::ifstream in(summary_path);
    const nlohmann::json s = nlohmann::json::parse(in);
    const nlohmann::json& st = s.at("stats");
    return {st.value("cpu_seconds", 0.0), st.value("integrated_particle_steps", 0.0)};
  } catch (const std::exception&) {
    return {0.0, 0.0};
  }
}

nlohmann::json cost_json(const DemMapSpec& spec, const MapGrid& cases, const std::vector<MapRow>& rows,
                         const GravityBeds& beds, const std::string& cases_dir) {
  nlohmann::json out = nlohmann::json::array();
  const std::size_t per_g = cases.cells_per_gravity() * cases.repeats();
  for (std::size_t g = 0; g < cases.n_gravity(); ++g) {
    std::vector<double> wall;
    double steps = 0.0, cpu = 0.0, integrated = 0.0, cpu_steps = 0.0;
    for (std::size_t k = g * per_g; k < (g + 1) * per_g && k < rows.size(); ++k) {
      if (rows[k].steps < 0) continue;
      wall.push_back(rows[k].wall_seconds);
      steps += static_cast<double>(rows[k].steps);
      const auto ci = case_cpu_and_integrated(cases_dir + "/" + case_directory_name(spec, cases.at(k)) + "/summary.json");
      if (ci[0] <= 0.0) continue;
      cpu += ci[0];
      integrated += ci[1];
      cpu_steps += static_cast<double>(rows[k].steps);
    }
    const double total = std::accumulate(wall.begin(), wall.end(), 0.0);
    const double grains = static_cast<double>(beds.beds[g]->grains.size());
    out.push_back({{"gravity_mps2", cases.gravities()[g]},
                   {"cases", wall.size()},
                   {"wall_seconds", total},
                   {"cpu_seconds", cpu},
                   {"median_case_seconds", median(wall)},
                   {"max_case_seconds", wall.empty() ? 0.0 : *std::max_element(wall.begin(), wall.end())},
                   {"mean_steps", wall.empty() ? 0.0 : steps / static_cast<double>(wall.size())},
                   {"particle_steps_per_second", total > 0 ? steps * grains / total : 0.0},
                   {"effective_particle_steps_per_cpu_second", cpu > 0 ? cpu_steps * grains / cpu : 0.0},
                   {"integrated_particle_steps_per_cpu_second", cpu > 0 ? integrated / cpu : 0.0},
                   {"integrated_fraction", cpu_steps > 0 ? integrated / (cpu_steps * grains) : 0.0},
                   {"definition", "wall_seconds: sum of the cases' wall times (threads share the cores); cpu_seconds: "
                                  "sum of the cases' thread CPU times; effective particle-steps: steps x grains; "
                                  "integrated: grain-steps actually integrated (frozen grains skipped)"}});
  }
  return out;
}

}  // namespace

nlohmann::json dem_map_json(const DemMapSpec& spec, const MapGrid& case_grid, const std::vector<MapRow>& rows,
                            const MapResult& result, const GravityBeds& beds, const nlohmann::json& collapse,
                            const MapRunInfo& info, const std::string& cases_dir) {
  const MapGrid cells = dem_cell_grid(spec);
  std::vector<CellCode> case_codes(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) case_codes[k] = cell_code(rows[k]);
  const std::vector<CellCode> cell_codes = combine_case_codes(case_grid, case_codes);
  nlohmann::json j = map_stats_to_json(compute_map_stats(cells, cell_codes), spec.gravity_labels);
  j["cross_gravity_agreement"]["decided_pairs"] = decided_agreement_json(cells, cell_codes);
  j["cross_gravity_agreement"]["definition"] =
      "all / pairs: fraction of (Fr, angle) cells with the same cell outcome (mixed and unresolved count as "
      "outcomes); decided_pairs: over the cells that are ricochet, roll_out or full_stop at both gravities";
  j["position_agreement"] = position_agreement_json(case_grid, case_codes);
  j["grid"] = grid_json(spec, case_grid);
  j["beds"] = beds.info;
  j["counts"] = {{"cases", case_grid.size()},
                 {"solved_this_run", result.solved_this_run},
                 {"from_checkpoint", result.from_checkpoint},
                 {"failed", result.failed},
                 {"unresolved", result.unresolved}};
  j["trajectory_collapse"] = collapse;
  j["cost"] = cost_json(spec, case_grid, rows, beds, cases_dir);
  j["timings"] = {{"wall_seconds", result.wall_seconds},
                  {"threads_per_rank", info.threads},
                  {"ranks", info.ranks},
                  {"resumed", info.resumed}};
  j["config"] = spec.resolved;
  j["metadata"] = run_metadata();
  return j;
}

}  // namespace drft::dem
