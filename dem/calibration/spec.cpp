#include "drft/calibration/spec.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"

namespace drft::calibration {

namespace {

using nlohmann::json;

std::vector<double> read_angles(ConfigReader& r, const std::string& key, const std::vector<double>& fallback) {
  const json* raw = r.raw(key);
  if (raw == nullptr) return fallback;
  const std::string path = r.path_of(key);
  if (!raw->is_array() || raw->empty()) {
    throw ConfigError(path, path + " = " + json_brief(*raw) + ": must be a non-empty array of angles [deg]");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < raw->size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const double v = ConfigReader::check_number((*raw)[i], p, Range::closed(-90.0, 90.0, "deg"));
    if (!out.empty() && !(v > out.back())) {
      throw ConfigError(p, p + " = " + json_brief((*raw)[i]) + ": angles must be strictly increasing");
    }
    out.push_back(v);
  }
  return out;
}

std::pair<double, double> read_pair(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2) {
    throw ConfigError(path, path + " = " + json_brief(v) + ": must be [beta_deg, gamma_deg]");
  }
  return {ConfigReader::check_number(v[0], path + "[0]", Range::closed(-90.0, 90.0, "deg")),
          ConfigReader::check_number(v[1], path + "[1]", Range::closed(-90.0, 90.0, "deg"))};
}

// A check section: false/absent disables it, true enables it with defaults, an object configures it.
std::optional<ConfigReader> check_section(ConfigReader& r, const std::string& key, bool& enabled) {
  const json* raw = r.raw(key);
  if (raw == nullptr) return std::nullopt;
  if (raw->is_boolean()) {
    enabled = raw->get<bool>();
    return std::nullopt;
  }
  if (!raw->is_object()) r.fail(key, "must be true, false or an object");
  enabled = true;
  return ConfigReader(*raw, r.path_of(key));
}

}  // namespace

CalibrationSpec read_calibration_spec(const json& root_json, const std::string& dir) {
  ConfigReader root(root_json, "");
  CalibrationSpec s;
  s.name = root.string("name", s.name);
  s.description = root.string("description", "");
  const json* bed = root.raw("bed");
  if (bed == nullptr) root.fail("bed", "required: a `drft dem bed` config object (grains, box, contact, ...)");
  if (!bed->is_object()) root.fail("bed", "must be an object (a `drft dem bed` config)");
  try {
    s.bed = dem::read_bed_job(*bed, dir);
  } catch (const ConfigError& e) {
    throw ConfigError("bed." + e.path(), "bed." + std::string(e.what()));
  }
  if (!s.bed.import_path.empty()) {
    throw ConfigError("bed.import", "bed.import: calibration builds its bed by deposition (import is not supported)");
  }
  s.bed_config = s.bed.resolved;

  ConfigReader p = root.object("plate");
  PlateSettings& pl = s.plate;
  pl.length_m = p.number("length_m", pl.length_m, Range::open(0.0, 10.0, "m"));
  pl.half_thickness_m = p.number("half_thickness_m", pl.half_thickness_m, Range::closed(0.0, 1.0, "m"));
  pl.speed_mps = p.number("speed_mps", pl.speed_mps, Range::open(0.0, 100.0, "m/s"));
  pl.max_depth_m = p.number("max_depth_m", pl.max_depth_m, Range::open(0.0, 10.0, "m"));
  pl.horizontal_depth_m = p.number("horizontal_depth_m", pl.horizontal_depth_m, Range::open(0.0, 10.0, "m"));
  pl.horizontal_travel_m = p.number("horizontal_travel_m", pl.horizontal_travel_m, Range::open(0.0, 10.0, "m"));
  pl.horizontal_skip_m = p.number("horizontal_skip_m", pl.horizontal_skip_m, Range::non_negative("m"));
  pl.skip_depth_over_d = p.number("skip_depth_over_d", pl.skip_depth_over_d, Range::non_negative());
  pl.skip_travel_over_d = p.number("skip_travel_over_d", pl.skip_travel_over_d, Range::non_negative());
  pl.steps_per_contact = p.number("steps_per_contact", pl.steps_per_contact, Range::closed(5.0, 1000.0));
  pl.sample_every_steps = static_cast<int>(p.integer("sample_every_steps", pl.sample_every_steps, 1, 1000000));
  p.finish();
  if (pl.horizontal_skip_m >= pl.horizontal_travel_m) {
    throw ConfigError("plate.horizontal_skip_m", "plate.horizontal_skip_m = " + std::to_string(pl.horizontal_skip_m) +
                                                     ": must be smaller than plate.horizontal_travel_m");
  }

  const std::vector<double> def = {-90, -60, -30, 0, 30, 60, 90};
  if (auto g = root.optional_object("grid")) {
    s.beta_deg = read_angles(*g, "beta_deg", def);
    s.gamma_deg = read_angles(*g, "gamma_deg", def);
    g->finish();
  } else {
    s.beta_deg = s.gamma_deg = def;
  }
  if (auto f = root.optional_object("fourier")) {
    s.fourier_full = f->boolean("full", s.fourier_full);
    f->finish();
  }

  if (auto c = root.optional_object("checks")) {
    s.inertial_target = c->number("inertial_number_target", s.inertial_target, Range::positive());
    if (auto sc = check_section(*c, "speed_halving", s.speed_check)) {
      if (const json* v = sc->raw("point_deg")) s.speed_check_deg = read_pair(*v, sc->path_of("point_deg"));
      sc->finish();
    }
    if (auto wc = check_section(*c, "wall", s.wall_check)) {
      s.wall_width_factor = wc->number("width_factor", s.wall_width_factor, Range::open(1.0, 10.0));
      if (const json* v = wc->raw("point_deg")) s.wall_check_deg = read_pair(*v, wc->path_of("point_deg"));
      wc->finish();
    }
    bool grav = false;
    if (auto gc = check_section(*c, "gravity", grav)) {
      if (const json* v = gc->raw("gravity")) s.gravity.gravity_mps2 = read_gravity(*v, gc->path_of("gravity"));
      if (const json* v = gc->raw("points_deg")) {
        const std::string path = gc->path_of("points_deg");
        if (!v->is_array() || v->empty()) throw ConfigError(path, path + ": must be a non-empty array of [beta, gamma]");
        for (std::size_t i = 0; i < v->size(); ++i) {
          s.gravity.points_deg.push_back(read_pair((*v)[i], path + "[" + std::to_string(i) + "]"));
        }
      }
      gc->finish();
    }
    s.gravity.enabled = grav;
    if (grav && s.gravity.points_deg.empty()) s.gravity.points_deg = {{0.0, 90.0}};
    c->finish();
  }

  bool lam = true;
  if (auto l = check_section(root, "lambda", lam)) {
    if (const json* v = l->raw("froude")) {
      const std::string path = l->path_of("froude");
      if (!v->is_array() || v->size() < 1) throw ConfigError(path, path + ": must be a non-empty array of Froude numbers");
      for (std::size_t i = 0; i < v->size(); ++i) {
        s.lambda.froude.push_back(
            ConfigReader::check_number((*v)[i], path + "[" + std::to_string(i) + "]", Range::open(0.0, 1000.0)));
      }
    }
    s.lambda.radius_m = l->number("radius_m", 0.0, Range::non_negative("m"));
    s.lambda.samples_per_run = static_cast<int>(l->integer("samples_per_run", s.lambda.samples_per_run, 10, 100000));
    l->finish();
  }
  s.lambda.enabled = lam;
  if (lam && s.lambda.froude.empty()) s.lambda.froude = {1, 3, 6, 12, 25};

  if (auto rep = root.optional_object("replicas")) {
    const std::string path = rep->path_of("seeds");
    const json* v = rep->raw("seeds");
    if (v == nullptr || !v->is_array() || v->empty()) {
      throw ConfigError(path, path + ": must be a non-empty array of bed seeds (integers), e.g. [2, 3]");
    }
    for (std::size_t i = 0; i < v->size(); ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      const double x = ConfigReader::check_number((*v)[i], at, Range::closed(0.0, 4.6e18));
      if (x != std::floor(x)) throw ConfigError(at, at + " = " + (*v)[i].dump() + ": must be a whole number (a seed)");
      const auto seed = static_cast<std::uint64_t>(x);
      if (seed == s.bed.deposit.seed || std::find(s.replica_seeds.begin(), s.replica_seeds.end(), seed) != s.replica_seeds.end()) {
        throw ConfigError(at, at + " = " + std::to_string(seed) + ": each bed needs its own seed (bed.seed is " +
                                  std::to_string(s.bed.deposit.seed) + ")");
      }
      s.replica_seeds.push_back(seed);
    }
    rep->finish();
  }

  if (auto pr = root.optional_object("projectile")) {
    s.projectile.radius_m = pr->number("radius_m", s.projectile.radius_m, Range::open(0.0, 10.0, "m"));
    s.projectile.density_kgpm3 = pr->number("density_kgpm3", s.projectile.density_kgpm3, Range::open(0.0, 1e6, "kg/m^3"));
    pr->finish();
  }
  root.finish();

  json& r = s.resolved;
  r["name"] = s.name;
  r["description"] = s.description;
  r["bed"] = s.bed_config;
  r["plate"] = {{"length_m", pl.length_m}, {"half_thickness_m", pl.half_thickness_m}, {"speed_mps", pl.speed_mps},
                {"max_depth_m", pl.max_depth_m}, {"horizontal_depth_m", pl.horizontal_depth_m},
                {"horizontal_travel_m", pl.horizontal_travel_m}, {"horizontal_skip_m", pl.horizontal_skip_m},
                {"skip_depth_over_d", pl.skip_depth_over_d}, {"skip_travel_over_d", pl.skip_travel_over_d},
                {"steps_per_contact", pl.steps_per_contact}, {"sample_every_steps", pl.sample_every_steps}};
  r["grid"] = {{"beta_deg", s.beta_deg}, {"gamma_deg", s.gamma_deg}};
  r["fourier"] = {{"full", s.fourier_full}};
  json gpts = json::array();
  for (const auto& q : s.gravity.points_deg) gpts.push_back({q.first, q.second});
  r["checks"] = {{"inertial_number_target", s.inertial_target},
                 {"speed_halving", s.speed_check ? json{{"point_deg", {s.speed_check_deg.first, s.speed_check_deg.second}}}
                                                 : json(false)},
                 {"wall", s.wall_check ? json{{"width_factor", s.wall_width_factor},
                                              {"point_deg", {s.wall_check_deg.first, s.wall_check_deg.second}}}
                                       : json(false)},
                 {"gravity", s.gravity.enabled ? json{{"gravity", s.gravity.gravity_mps2}, {"points_deg", gpts}}
                                               : json(false)}};
  r["lambda"] = s.lambda.enabled ? json{{"froude", s.lambda.froude}, {"radius_m", s.lambda.radius_m},
                                        {"samples_per_run", s.lambda.samples_per_run}}
                                 : json(false);
  r["projectile"] = {{"radius_m", s.projectile.radius_m}, {"density_kgpm3", s.projectile.density_kgpm3}};
  if (!s.replica_seeds.empty()) r["replicas"] = {{"seeds", s.replica_seeds}};  // absent: one bed, as before
  return s;
}

}  // namespace drft::calibration
