#include "drft/campaign/map_paths.hpp"

#include <algorithm>
#include <cmath>

#include "drft/common/error.hpp"

namespace drft {

PathPlan path_plan(std::size_t n_angle, std::size_t n_froude, std::size_t sets) {
  PathPlan plan;
  sets = std::max<std::size_t>(1, sets);
  if (n_angle * n_froude * sets > kFullPathCells) {
    while (plan.slots(n_angle, n_froude) * sets > kMaxSubsampledPaths) ++plan.stride;
  }
  const double paths = static_cast<double>(plan.slots(n_angle, n_froude) * sets);
  const double points = std::floor(kPathBudgetBytes / (24.0 * std::max(1.0, paths)));
  plan.max_points = static_cast<std::size_t>(std::clamp(points, 24.0, 150.0));
  return plan;
}

namespace {
double round3(double v) { return std::round(v * 1e3) / 1e3; }
}  // namespace

CasePath reduce_path(const CasePath& full, std::size_t max_points) {
  CasePath out;
  out.t_max_depth = round3(full.t_max_depth);
  out.x_max_depth = round3(full.x_max_depth);
  out.max_depth = round3(full.max_depth);
  const std::size_t n = full.t.size();
  if (n == 0) return out;
  const std::size_t m = std::max<std::size_t>(2, std::min(n, max_points));
  std::size_t last = n;  // index taken last, to skip repeats
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = m == 1 ? 0 : static_cast<std::size_t>(std::llround(static_cast<double>(k) * static_cast<double>(n - 1) / static_cast<double>(m - 1)));
    if (i == last) continue;
    last = i;
    out.t.push_back(round3(full.t[i]));
    out.x.push_back(round3(full.x[i]));
    out.z.push_back(round3(full.z[i]));
  }
  return out;
}

void set_max_depth_from_samples(CasePath& p) {
  if (p.z.empty()) return;
  const auto it = std::max_element(p.z.begin(), p.z.end());
  const std::size_t k = static_cast<std::size_t>(it - p.z.begin());
  p.t_max_depth = p.t[k];
  p.x_max_depth = p.x[k];
  p.max_depth = p.z[k] + 1.0;
}

void PathStore::put(const MapCase& c, CasePath path) {
  std::lock_guard<std::mutex> lock(mutex_);
  paths_[Key{c.gravity_index, c.angle_index, c.froude_index, c.repeat}] = std::move(path);
}

nlohmann::json paths_to_json(const PathStore& store, const PathPlan& plan, bool froude_exact) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [key, p] : store.paths()) {
    list.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), p.t, p.x, p.z,
                    {p.t_max_depth, p.x_max_depth, p.max_depth}});
  }
  return {{"format", "drft-map-trajectories/1"},
          {"stride", plan.stride},
          {"max_points", plan.max_points},
          {"froude_exact", froude_exact},
          {"columns", "gravity_index, angle_index, froude_index, position, t_scaled[], x_over_radius[], "
                      "z_over_radius[] (centre, down), [t, x / R, lowest-point depth / R] at max depth"},
          {"paths", std::move(list)}};
}

void paths_from_json(const nlohmann::json& j, const std::string& source, PathStore& store, PathPlan& plan,
                     bool& froude_exact) {
  try {
    if (j.at("format").get<std::string>() != "drft-map-trajectories/1") throw Error("unknown format");
    plan.stride = j.at("stride").get<std::size_t>();
    plan.max_points = j.at("max_points").get<std::size_t>();
    froude_exact = j.at("froude_exact").get<bool>();
    if (plan.stride < 1) throw Error("stride must be >= 1");
    for (const auto& e : j.at("paths")) {
      MapCase c;
      c.gravity_index = e.at(0).get<std::size_t>();
      c.angle_index = e.at(1).get<std::size_t>();
      c.froude_index = e.at(2).get<std::size_t>();
      c.repeat = e.at(3).get<std::size_t>();
      CasePath p;
      p.t = e.at(4).get<std::vector<double>>();
      p.x = e.at(5).get<std::vector<double>>();
      p.z = e.at(6).get<std::vector<double>>();
      if (p.x.size() != p.t.size() || p.z.size() != p.t.size()) throw Error("path columns of unequal length");
      p.t_max_depth = e.at(7).at(0).get<double>();
      p.x_max_depth = e.at(7).at(1).get<double>();
      p.max_depth = e.at(7).at(2).get<double>();
      store.put(c, std::move(p));
    }
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(source, source + ": malformed trajectories file: " + e.what());
  } catch (const Error& e) {
    throw ConfigError(source, source + ": malformed trajectories file: " + e.what());
  }
}

}  // namespace drft
