#include "drft/solver/map_spec.hpp"

#include <cmath>
#include <sstream>

#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/impact_config.hpp"

namespace drft {

MapGrid map_grid(const MapSpec& spec) {
  return MapGrid(spec.gravities_mps2, axis_values(spec.froude), axis_values(spec.angle_deg));
}

namespace {

constexpr long long kMaxAxisCount = 1000000000LL;

AxisSpec read_axis(ConfigReader& r, const Range& range) {
  AxisSpec a;
  a.min = r.require_number("min", range);
  a.max = r.require_number("max", range);
  if (!r.has("count")) r.fail("count", "required integer is missing");
  a.count = static_cast<long>(r.integer("count", 1, 1, kMaxAxisCount));
  if (a.min > a.max) r.fail("max", "must be >= min (" + json_brief(Json(a.min)) + ")");
  if (a.count > 1 && a.min == a.max) r.fail("count", "must be 1 when min == max");
  r.finish();
  return a;
}

void read_gravities(const Json* value, MapSpec& spec) {
  if (!value) {
    spec.gravities_mps2 = {9.81};
    spec.gravity_labels = {"earth"};
    return;
  }
  if (!value->is_array()) {  // a single gravity is accepted too
    spec.gravities_mps2 = {read_gravity(*value, "gravity")};
    spec.gravity_labels = {value->is_string() ? value->get<std::string>() : ""};
    return;
  }
  if (value->empty()) throw ConfigError("gravity", "gravity = []: must list at least one gravity");
  for (std::size_t k = 0; k < value->size(); ++k) {
    const Json& g = (*value)[k];
    spec.gravities_mps2.push_back(read_gravity(g, "gravity[" + std::to_string(k) + "]"));
    spec.gravity_labels.push_back(g.is_string() ? g.get<std::string>() : "");
  }
}

void read_froude_axis(ConfigReader& map, MapSpec& spec) {
  const bool has_fr = map.has("froude");
  const bool has_v = map.has("speed_mps");
  if (has_fr && has_v) map.fail("speed_mps", "give either map.froude or map.speed_mps, not both");
  if (!has_fr && !has_v) map.fail("froude", "required: map.froude {min, max, count} or map.speed_mps {...}");
  if (has_fr) {
    ConfigReader fr = map.object("froude");
    spec.froude = read_axis(fr, Range::open_closed(0.0, 1000.0));
    return;
  }
  ConfigReader v = map.object("speed_mps");
  const Json* ref = v.raw("reference_gravity");
  const std::string ref_path = v.path_of("reference_gravity");
  spec.speed_reference_gravity_mps2 = ref ? read_gravity(*ref, ref_path) : 9.81;
  spec.speed_mps = read_axis(v, Range::open_closed(0.0, 1e4, "m/s"));
  const double R = spec.base.projectile.radius_m;
  const double g = spec.speed_reference_gravity_mps2;
  spec.froude = {froude(spec.speed_mps.min, g, R), froude(spec.speed_mps.max, g, R), spec.speed_mps.count};
}

RefineOptions read_refine(ConfigReader& r) {
  RefineOptions o;
  o.mode = r.choice("mode", "full", {"full", "adaptive"}) == "full" ? RefineMode::Full : RefineMode::Adaptive;
  o.coarse_step = static_cast<long>(r.integer("coarse_step", o.coarse_step, 2, 1 << 20));
  if ((o.coarse_step & (o.coarse_step - 1)) != 0) r.fail("coarse_step", "must be a power of 2");
  r.finish();
  return o;
}

MapDebugOptions read_debug(ConfigReader& r) {
  MapDebugOptions d;
  if (const Json* cells = r.raw("fail_cells")) {
    const std::string path = r.path_of("fail_cells");
    if (!cells->is_array()) r.fail("fail_cells", "must be a list of [gravity, angle, froude] index triples");
    for (std::size_t k = 0; k < cells->size(); ++k) {
      const Json& c = (*cells)[k];
      const std::string p = path + "[" + std::to_string(k) + "]";
      if (!c.is_array() || c.size() != 3) {
        throw ConfigError(p, p + " = " + json_brief(c) + ": must be [gravity index, angle index, froude index]");
      }
      std::array<long, 3> idx{};
      for (std::size_t i = 0; i < 3; ++i) {
        idx[i] = static_cast<long>(ConfigReader::check_number(c[i], p + "[" + std::to_string(i) + "]",
                                                              Range::closed(0.0, 1e12)));
      }
      d.fail_cells.push_back(idx);
    }
  }
  d.delay_ms = r.number("delay_ms", 0.0, Range::closed(0.0, 1e4, "ms"));
  r.finish();
  return d;
}

ConfigReader sub_or_empty(ConfigReader& r, const std::string& key, const Json& empty) {
  auto o = r.optional_object(key);
  return o ? *o : ConfigReader(empty, r.path_of(key));
}

void check_cell_limit(const MapSpec& spec, bool force) {
  const double cells = static_cast<double>(spec.froude.count) * static_cast<double>(spec.angle_deg.count) *
                       static_cast<double>(spec.gravities_mps2.size());
  if (cells <= kMaxCellsWithoutForce || force) return;
  std::ostringstream msg;
  msg << "map.angle_deg.count x map." << (spec.speed_reference_gravity_mps2 > 0 ? "speed_mps" : "froude")
      << ".count x gravity = " << spec.angle_deg.count << " x " << spec.froude.count << " x "
      << spec.gravities_mps2.size() << " = " << cells << " cells: more than 1e7 cells needs --force";
  throw ConfigError("map", msg.str());
}

}  // namespace

MapSpec read_map_config(const Json& root, const std::string& config_dir, bool force) {
  ConfigReader r(root, "");
  MapSpec spec;
  const Json empty = Json::object();
  r.string("description", "");
  read_gravities(r.raw("gravity"), spec);
  ConfigReader proj = sub_or_empty(r, "projectile", empty);
  spec.base.projectile = read_projectile(proj);
  const Json* med = r.raw("medium");
  spec.base.medium = resolve_medium(med ? *med : Json("generic_li2013"), "medium", config_dir);
  ConfigReader solver = sub_or_empty(r, "solver", empty);
  spec.base.solver = read_solver_options(solver);
  ConfigReader outcome = sub_or_empty(r, "outcome", empty);
  spec.base.outcome = read_outcome_options(outcome);
  spec.base.output.trajectory = false;
  spec.base.gravity_mps2 = spec.gravities_mps2.front();

  ConfigReader map = r.object("map");
  read_froude_axis(map, spec);
  ConfigReader angle = map.object("angle_deg");
  spec.angle_deg = read_axis(angle, Range::open_closed(0.0, 90.0, "deg"));
  ConfigReader refine = sub_or_empty(map, "refine", empty);
  spec.refine = read_refine(refine);
  ConfigReader debug = sub_or_empty(map, "debug", empty);
  spec.debug = read_debug(debug);
  map.finish();
  r.finish();
  check_cell_limit(spec, force);
  return spec;
}

namespace {
Json axis_to_json(const AxisSpec& a) { return {{"min", a.min}, {"max", a.max}, {"count", a.count}}; }
}  // namespace

Json map_spec_to_json(const MapSpec& spec, bool with_debug) {
  Json gravity = Json::array();
  for (std::size_t k = 0; k < spec.gravities_mps2.size(); ++k) gravity.push_back(spec.gravities_mps2[k]);
  Json map = {{"froude", axis_to_json(spec.froude)},
              {"angle_deg", axis_to_json(spec.angle_deg)},
              {"refine", {{"mode", to_string(spec.refine.mode)}, {"coarse_step", spec.refine.coarse_step}}}};
  if (spec.speed_reference_gravity_mps2 > 0) {
    Json v = axis_to_json(spec.speed_mps);
    v["reference_gravity"] = spec.speed_reference_gravity_mps2;
    map["speed_mps"] = v;
  }
  if (with_debug) {
    map["debug"] = {{"fail_cells", spec.debug.fail_cells}, {"delay_ms", spec.debug.delay_ms}};
  }
  return {{"gravity", gravity},
          {"gravity_labels", spec.gravity_labels},
          {"projectile", projectile_to_json(spec.base.projectile)},
          {"medium", medium_to_json(spec.base.medium)},
          {"solver", solver_options_to_json(spec.base.solver)},
          {"outcome", outcome_options_to_json(spec.base.outcome)},
          {"map", map}};
}

}  // namespace drft
