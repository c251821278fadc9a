#include "map_page_data.hpp"

#include "map_csv_read.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "drft/campaign/map_paths.hpp"
#include "drft/campaign/map_row.hpp"
#include "drft/common/error.hpp"
#include "drft/common/metadata.hpp"
#include "drft/dem/dem_output.hpp"

namespace drft::cli {

namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const std::string& path) {
  try {
    return nlohmann::json::parse(read_map_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(path, path + ": not valid JSON: " + e.what());
  }
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The distinct values of one axis in order of first appearance.
std::vector<double> distinct(const std::vector<CsvCase>& rows, double CsvCase::*field, std::size_t limit) {
  std::vector<double> v;
  for (std::size_t k = 0; k < limit; ++k) {
    const double x = rows[k].*field;
    bool seen = false;
    for (double y : v) seen = seen || y == x;
    if (!seen) v.push_back(x);
  }
  return v;
}

char combined_code(const std::vector<char>& codes) {
  std::vector<CellCode> c;
  for (char ch : codes) c.push_back(ch == '9' ? CellCode::Unknown : static_cast<CellCode>(ch - '0'));
  const CellCode k = combine_repeats(c.data(), c.size());
  return k == CellCode::Unknown ? '9' : static_cast<char>('0' + static_cast<int>(k));
}

std::string gravity_dir_name(const std::string& label, double g) {
  if (!label.empty()) return label;
  char buf[32];
  std::snprintf(buf, sizeof buf, "g%.6g", g);
  return buf;
}

nlohmann::json path_json(const CasePath& p) {
  return {{"t", p.t}, {"x", p.x}, {"z", p.z}, {"m", {p.t_max_depth, p.x_max_depth, p.max_depth}}};
}

}  // namespace


nlohmann::json map_page_entry(const std::string& dir) {
  if (!fs::is_directory(dir)) throw ConfigError(dir, dir + ": not a directory");
  const std::string json_path = (fs::path(dir) / "map.json").string();
  const std::string csv_path = (fs::path(dir) / "map.csv").string();
  const nlohmann::json summary = read_json(json_path);
  if (summary.contains("grid") && summary["grid"].is_object() && summary["grid"].contains("axes")) {
    throw ConfigError(json_path, json_path + ": a map over generic axes (map.axes): the explorer page shows Fr x angle "
                                             "maps only (map.png / map.svg show this one)");
  }
  const std::vector<CsvCase> rows = read_map_csv(csv_path);
  const nlohmann::json& config = summary.contains("config") ? summary["config"] : nlohmann::json::object();
  const bool dem = summary.contains("position_agreement") || config.contains("bed");
  if (!summary.contains("gravities") || !summary["gravities"].is_array() || summary["gravities"].empty()) {
    throw ConfigError(json_path, json_path + ": no \"gravities\" (not a map.json)");
  }

  nlohmann::json m;
  m["kind"] = dem ? "dem" : "drft";
  m["source"] = dir;
  m["heading"] = dem ? "DEM behaviour map" : "DRFT behaviour map";
  double radius = 0;
  try {
    radius = config.at("projectile").at("radius_m").get<double>();
  } catch (const nlohmann::json::exception&) {
    throw ConfigError(json_path, json_path + ": no config.projectile.radius_m");
  }
  m["radius_m"] = radius;
  if (config.contains("medium") && config["medium"].is_object() && config["medium"].contains("name")) {
    m["medium"] = config["medium"]["name"];
  } else if (dem && config.contains("bed") && config["bed"].is_object() && config["bed"].contains("config")) {
    m["medium"] = "DEM bed " + config["bed"]["config"].dump();
  } else {
    m["medium"] = "";
  }
  m["description"] = config.contains("description") && config["description"].is_string() ? config["description"] : "";

  // Gravities, fractions, agreement from map.json.
  nlohmann::json gravities = nlohmann::json::array();
  std::vector<std::string> labels;
  for (const auto& g : summary["gravities"]) {
    nlohmann::json e;
    e["g"] = g.value("gravity_mps2", 0.0);
    e["label"] = g.value("label", std::string());
    labels.push_back(e["label"].get<std::string>());
    e["fractions"] = g.value("area_fractions", nlohmann::json::object());
    e["ratio"] = g.value("roll_out_to_ricochet_area_ratio", nlohmann::json(nullptr));
    gravities.push_back(e);
  }
  const std::size_t ng = gravities.size();
  m["gravities"] = gravities;
  m["agreement"] = nlohmann::json(nullptr);
  if (summary.contains("cross_gravity_agreement") && summary["cross_gravity_agreement"].contains("all")) {
    m["agreement"] = summary["cross_gravity_agreement"]["all"];
  }

  // The grid from the rows: gravity-major, then angle, then Fr, then position.
  std::size_t np = 1;
  for (const CsvCase& c : rows) np = std::max(np, c.position + 1);
  if (rows.empty() || rows.size() % (ng * np) != 0) {
    throw ConfigError(csv_path, csv_path + ": " + std::to_string(rows.size()) + " rows do not fill " +
                                    std::to_string(ng) + " gravities x " + std::to_string(np) + " positions");
  }
  const std::size_t per_g = rows.size() / ng;
  const std::vector<double> froude = distinct(rows, &CsvCase::froude, per_g);
  const std::vector<double> angle = distinct(rows, &CsvCase::angle, per_g);
  const std::size_t nf = froude.size(), na = angle.size();
  if (na * nf * np != per_g) {
    throw ConfigError(csv_path, csv_path + ": rows are not a full grid (" + std::to_string(na) + " angles x " +
                                    std::to_string(nf) + " Fr x " + std::to_string(np) + " positions != " +
                                    std::to_string(per_g) + " rows per gravity)");
  }
  m["froude"] = froude;
  m["angle_deg"] = angle;
  m["positions"] = np;

  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t g = 0; g < ng; ++g) {
    std::string combined(na * nf, '9');
    std::vector<std::string> codes(np, std::string(na * nf, '9'));
    std::vector<nlohmann::json> depth(np, nlohmann::json::array()), end(np, nlohmann::json::array());
    for (std::size_t k = 0; k < na * nf; ++k) {
      std::vector<char> repeat_codes;
      for (std::size_t p = 0; p < np; ++p) {
        const CsvCase& c = rows[g * per_g + k * np + p];
        const std::size_t ia = k / nf, jf = k % nf;
        if (c.froude != froude[jf] || c.angle != angle[ia] || c.position != p) {
          throw ConfigError(csv_path, csv_path + ":" + std::to_string(g * per_g + k * np + p + 2) +
                                          ": row out of the grid order (gravity, angle, Fr, position)");
        }
        codes[p][k] = c.code;
        depth[p].push_back(number_or_null(c.depth));
        end[p].push_back(number_or_null(c.end));
        repeat_codes.push_back(c.code);
      }
      combined[k] = np == 1 ? repeat_codes[0] : combined_code(repeat_codes);
    }
    nlohmann::json pos = nlohmann::json::array();
    for (std::size_t p = 0; p < np; ++p) pos.push_back({{"code", codes[p]}, {"depth", depth[p]}, {"end", end[p]}});
    cells.push_back({{"code", combined}, {"pos", pos}});
  }
  m["cells"] = cells;

  // Trajectories.
  PathStore store;
  PathPlan plan;
  bool froude_exact = false;
  std::string note;
  const std::string traj_path = (fs::path(dir) / "map_trajectories.json").string();
  if (!dem && fs::exists(traj_path)) {
    paths_from_json(read_json(traj_path), traj_path, store, plan, froude_exact);
  } else if (dem) {
    plan = path_plan(na, nf, ng * np);
    for (std::size_t g = 0; g < ng; ++g) {
      for (std::size_t ia = 0; ia < na; ++ia) {
        for (std::size_t jf = 0; jf < nf; ++jf) {
          if (!plan.sampled(ia, jf)) continue;
          for (std::size_t p = 0; p < np; ++p) {
            char name[96];
            std::snprintf(name, sizeof name, "a%05.2f_fr%06.3f_p%zu", angle[ia], froude[jf], p);
            const fs::path file = fs::path(dir) / "cases" / gravity_dir_name(labels[g], gravities[g]["g"].get<double>()) / name / "trajectory.csv";
            if (!fs::exists(file)) continue;
            const dem::ScaledPath sp = dem::read_scaled_path(file.string());
            CasePath full{sp.t_scaled, sp.x_over_radius, sp.z_over_radius, 0, 0, 0};
            set_max_depth_from_samples(full);
            MapCase c;
            c.gravity_index = g, c.angle_index = ia, c.froude_index = jf, c.repeat = p;
            store.put(c, reduce_path(full, plan.max_points));
          }
        }
      }
    }
  }
  if (!store.paths().empty()) {
    const std::size_t sets = froude_exact ? 1 : ng;
    nlohmann::json s = nlohmann::json::array();
    for (std::size_t g = 0; g < sets; ++g) {
      nlohmann::json by_pos = nlohmann::json::array();
      for (std::size_t p = 0; p < np; ++p) by_pos.push_back(nlohmann::json::array());
      for (std::size_t p = 0; p < np; ++p) {
        nlohmann::json list = nlohmann::json::array();
        for (std::size_t k = 0; k < plan.slots(na, nf); ++k) list.push_back(nullptr);
        by_pos[p] = std::move(list);
      }
      s.push_back(std::move(by_pos));
    }
    for (const auto& [key, path] : store.paths()) {
      const auto [g, ia, jf, p] = key;
      if (g >= sets || p >= np || ia >= na || jf >= nf || !plan.sampled(ia, jf)) continue;
      s[g][p][plan.slot(ia, jf, nf)] = path_json(path);
    }
    char buf[320];
    std::snprintf(buf, sizeof buf, "Trajectories: %zu, at most %zu points each, %s%s.", store.paths().size(),
                  plan.max_points,
                  plan.stride == 1 ? "for every cell" : ("for every " + std::to_string(plan.stride) + "th cell along both axes (the map is larger than " + std::to_string(kFullPathCells) + " cells)").c_str(),
                  froude_exact ? "; the solver works in Froude-scaled units, so one set of scaled trajectories serves every gravity" : "");
    note = buf;
    m["paths"] = {{"stride", plan.stride}, {"max_points", plan.max_points}, {"froude_exact", froude_exact},
                  {"note", note}, {"sets", std::move(s)}};
  } else {
    m["paths"] = {{"stride", 1}, {"froude_exact", false}, {"note", "No trajectories were stored with this map."},
                  {"sets", nlohmann::json::array()}};
  }
  return m;
}

nlohmann::json map_page_data(const std::vector<std::string>& dirs) {
  nlohmann::json maps = nlohmann::json::array();
  for (const std::string& d : dirs) maps.push_back(map_page_entry(d));
  return {{"format", "drft-map-page/1"}, {"generator", version_string()}, {"maps", std::move(maps)}};
}

}  // namespace drft::cli
