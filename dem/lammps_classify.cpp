#include "drft/dem/lammps_classify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "drft/common/atomic_file.hpp"
#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/metadata.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/dem/dem_output.hpp"
#include "drft/dem/lammps_deck.hpp"

namespace drft::dem {

namespace {

[[noreturn]] void bad(const std::string& path, int line, const std::string& what) {
  throw ConfigError(path, path + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

// Column indices of the dump's ITEM: ATOMS header.
struct Columns {
  int id = -1, x = -1, y = -1, vx = -1, vy = -1, wz = -1, contacts = -1;
  std::size_t count = 0;
};

Columns parse_columns(const std::string& header, const std::string& path, int line) {
  std::istringstream hs(header.substr(11));
  std::vector<std::string> names;
  for (std::string c; hs >> c;) names.push_back(c);
  auto at = [&](const char* n) {
    const auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
  };
  Columns c{at("id"), at("x"), at("y"), at("vx"), at("vy"), at("omegaz"), at("c_contacts"), names.size()};
  if (std::min({c.id, c.x, c.y, c.vx, c.vy, c.wz, c.contacts}) < 0) {
    bad(path, line, "ITEM: ATOMS needs columns id x y vx vy omegaz c_contacts (the exported deck's dump)");
  }
  return c;
}

ProjectileState to_state(const std::vector<double>& v, const Columns& c, double t) {
  ProjectileState s;
  s.t_s = t;
  s.x_m = v[static_cast<std::size_t>(c.x)];
  s.z_m = -v[static_cast<std::size_t>(c.y)];
  s.vx_mps = v[static_cast<std::size_t>(c.vx)];
  s.vz_mps = -v[static_cast<std::size_t>(c.vy)];
  s.omega_radps = -v[static_cast<std::size_t>(c.wz)];
  s.grain_contacts = static_cast<int>(std::lround(v[static_cast<std::size_t>(c.contacts)]));
  return s;
}

double number_at(const nlohmann::json& j, const char* a, const char* b = nullptr) {
  const nlohmann::json& v = b ? j.at(a).at(b) : j.at(a);
  return v.get<double>();
}

ImpactResult result_inputs(const nlohmann::json& m) {
  ImpactResult r;
  r.gravity_mps2 = number_at(m, "classifier", "gravity_mps2");
  r.radius_m = number_at(m, "projectile", "radius_m");
  r.simulated_mass_kg = number_at(m, "projectile", "simulated_mass_kg");
  r.mass_thickness_m = number_at(m, "projectile", "mass_thickness_m");
  r.mass_convention = m.at("projectile").at("mass_convention").get<std::string>();
  r.mass_per_length_kgpm = number_at(m, "projectile", "mass_per_length_kgpm");
  r.speed_mps = number_at(m, "launch", "speed_mps");
  r.froude = number_at(m, "launch", "froude");
  r.angle_rad = number_at(m, "launch", "angle_rad");
  r.launch_x_m = number_at(m, "launch", "nominal_x_m");
  r.launch_advance_s = number_at(m, "launch", "advance_s");
  r.dt_s = number_at(m, "dt_s");
  r.collision_duration_s = number_at(m, "time_step", "collision_duration_s");
  r.dt_warning = m.at("time_step").at("warning").get<std::string>();
  return r;
}

ClassifierGeometry geometry(const nlohmann::json& m) {
  const nlohmann::json& c = m.at("classifier");
  ClassifierGeometry g{c.at("gravity_mps2").get<double>(), c.at("radius_m").get<double>(),
                       c.at("surface_z_m").get<double>(), std::nullopt, std::nullopt};
  if (!c.at("left_limit_m").is_null()) g.left_limit_m = c.at("left_limit_m").get<double>();
  if (!c.at("right_limit_m").is_null()) g.right_limit_m = c.at("right_limit_m").get<double>();
  return g;
}

TrajectorySample sample(const ProjectileState& s) {
  return {s.t_s, s.x_m, s.z_m, s.phi_rad, s.vx_mps, s.vz_mps, s.omega_radps, s.grain_contacts};
}

}  // namespace

nlohmann::json read_lammps_manifest(const std::string& dir) {
  const std::string path = dir + "/lammps_export.json";
  std::ifstream in(path);
  if (!in) bad(path, 0, "cannot open the export manifest (is DIR a `drft dem export-lammps` directory?)");
  nlohmann::json m;
  try {
    in >> m;
  } catch (const std::exception& e) {
    bad(path, 0, std::string("bad JSON: ") + e.what());
  }
  if (!m.is_object() || m.value("format", "") != kLammpsExportFormat) {
    bad(path, 0, std::string("not a drft LAMMPS export (format must be \"") + kLammpsExportFormat + "\")");
  }
  return m;
}

std::vector<ProjectileState> read_lammps_projectile_dump(const std::string& path, const nlohmann::json& m) {
  std::ifstream in(path);
  if (!in) bad(path, 0, "cannot open the LAMMPS projectile dump (has the deck been run? see run_all.sh)");
  const double dt = number_at(m, "dt_s"), advance = number_at(m, "launch", "advance_s");
  const long long id = m.at("projectile_id").get<long long>();
  std::vector<ProjectileState> out;
  std::string s;
  int line = 0;
  long long step = -1;
  Columns cols;
  bool atoms = false;  // inside an ITEM: ATOMS block
  while (std::getline(in, s)) {
    ++line;
    if (s.rfind("ITEM:", 0) == 0) atoms = false;
    if (s.rfind("ITEM: TIMESTEP", 0) == 0) {
      if (!std::getline(in, s) || !(std::istringstream(s) >> step)) bad(path, line + 1, "bad timestep");
      ++line;
    } else if (s.rfind("ITEM: ATOMS", 0) == 0) {
      cols = parse_columns(s, path, line);
      atoms = true;
    } else if (atoms) {
      std::istringstream ls(s);
      std::vector<double> v;
      for (double d; ls >> d;) v.push_back(d);
      if (v.size() < cols.count) bad(path, line, "atom line has fewer columns than ITEM: ATOMS");
      if (std::llround(v[static_cast<std::size_t>(cols.id)]) != id) continue;
      if (!out.empty() && !(static_cast<double>(step) * dt - advance > out.back().t_s)) continue;  // repeated step
      out.push_back(to_state(v, cols, static_cast<double>(step) * dt - advance));
    }
  }
  if (out.empty()) bad(path, 0, "no state of the projectile (atom " + std::to_string(id) + ") in the dump");
  out.front().phi_rad = m.at("launch").value("phi0_rad", 0.0);
  for (std::size_t k = 1; k < out.size(); ++k) {
    const double h = out[k].t_s - out[k - 1].t_s;
    out[k].phi_rad = out[k - 1].phi_rad + 0.5 * h * (out[k].omega_radps + out[k - 1].omega_radps);
  }
  return out;
}

LammpsRunCost read_lammps_log(const std::string& path) {
  LammpsRunCost c;
  std::ifstream in(path);
  std::string s;
  while (std::getline(in, s)) {
    if (s.rfind("LAMMPS (", 0) == 0 && c.version.empty()) c.version = s;
    double t = 0.0;
    int p = 0;
    long long n = 0;
    if (std::sscanf(s.c_str(), "Loop time of %lf on %d procs for %lld steps", &t, &p, &n) == 3) {
      c.loop_seconds += t;
      c.ranks = p;
      c.steps += n;
    }
  }
  return c;
}

ImpactResult classify_lammps_states(const nlohmann::json& m, const std::vector<ProjectileState>& states) {
  ImpactResult r = result_inputs(m);
  ConfigReader outcome(m.at("outcome"), "outcome");
  ImpactClassifier classifier(read_impact_outcome(outcome), geometry(m));
  const double dt = r.dt_s, advance = r.launch_advance_s;
  bool decided = false;
  for (const ProjectileState& s : states) {
    r.trajectory.push_back(sample(s));
    if (r.trajectory.size() > 1 && classifier.update(s)) {
      decided = true;
      break;
    }
  }
  apply_verdict(classifier.verdict(), r);
  if (!decided) {
    r.outcome = Outcome::Unresolved;
    r.reason = "run_end: the LAMMPS run ended before an outcome (export with a longer --duration-s)";
    r.end_time_s = r.trajectory.back().t_s;
  }
  r.steps = std::llround((r.trajectory.back().t_s + advance) / dt);
  r.integrated_grain_steps = static_cast<double>(r.steps) * m.at("grains").get<double>();  // LAMMPS moves every grain
  return r;
}

nlohmann::json lammps_engine_json(const nlohmann::json& m, const LammpsRunCost& c) {
  return {{"name", "lammps"},
          {"release_conventions", m.at("lammps_release")},
          {"version", c.version},
          {"ranks", c.ranks},
          {"steps_run", c.steps},
          {"loop_seconds", c.loop_seconds},
          {"pair_coeff", m.at("pair_coeff")},
          {"wall_model", m.at("wall_model")},
          {"not_mapped", m.at("not_mapped")}};
}

LammpsCaseResult classify_lammps_deck(const std::string& dir, const std::string& command) {
  const nlohmann::json m = read_lammps_manifest(dir);
  LammpsCaseResult c;
  c.result = classify_lammps_states(m, read_lammps_projectile_dump(dir + "/projectile.dump", m));
  const LammpsRunCost cost = read_lammps_log(dir + "/log.lammps");
  c.result.wall_seconds = cost.loop_seconds;
  c.result.cpu_seconds = cost.loop_seconds * std::max(1, cost.ranks);
  c.summary = {{"command", command}};
  c.summary.update(impact_result_json(c.result, m.at("grains").get<std::size_t>()));
  c.summary["engine"] = lammps_engine_json(m, cost);
  c.summary["config"] = m.at("config");
  c.summary["metadata"] = run_metadata();
  return c;
}

void write_lammps_case(const LammpsCaseResult& c, const std::string& out_dir) {
  ensure_directory(out_dir);
  write_trajectory_csv(out_dir + "/trajectory.csv", c.result);
  write_file_atomic(out_dir + "/summary.json", c.summary.dump(2) + "\n");
}

}  // namespace drft::dem
