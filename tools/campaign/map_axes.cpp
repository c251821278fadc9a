#include "drft/campaign/map_axes.hpp"

#include <sstream>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft {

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

void read_froude_axis(ConfigReader& map, double radius_m, MapAxes& axes) {
  const bool has_fr = map.has("froude");
  const bool has_v = map.has("speed_mps");
  if (has_fr && has_v) map.fail("speed_mps", "give either map.froude or map.speed_mps, not both (on the command line: --unset "
                                           "map.froude --set map.speed_mps={...})");
  if (!has_fr && !has_v) map.fail("froude", "required: map.froude {min, max, count} or map.speed_mps {...}");
  if (has_fr) {
    ConfigReader fr = map.object("froude");
    axes.froude = read_axis(fr, Range::open_closed(0.0, 1000.0));
    return;
  }
  ConfigReader v = map.object("speed_mps");
  const Json* ref = v.raw("reference_gravity");
  const std::string ref_path = v.path_of("reference_gravity");
  axes.speed_reference_gravity_mps2 = ref ? read_gravity(*ref, ref_path) : 9.81;
  axes.speed_mps = read_axis(v, Range::open_closed(0.0, 1e4, "m/s"));
  const double g = axes.speed_reference_gravity_mps2;
  axes.froude = {froude(axes.speed_mps.min, g, radius_m), froude(axes.speed_mps.max, g, radius_m), axes.speed_mps.count};
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

GenericAxis read_generic_axis(const Json& value, const std::string& path) {
  ConfigReader r(value, path);
  GenericAxis a;
  a.key = r.require_string("key");
  if (a.key.empty() || a.key.front() == '.' || a.key.back() == '.' || a.key.find("..") != std::string::npos) {
    r.fail("key", "must be a dotted config key such as \"medium.lambda\"");
  }
  if (a.key == "map" || a.key.rfind("map.", 0) == 0) r.fail("key", "must be a key of the cell config, not of map");
  if (a.key == "gravity" || a.key.rfind("gravity.", 0) == 0) {
    r.fail("key", "gravity is the map's panels: list the gravities in \"gravity\" instead");
  }
  a.range = read_axis(r, Range::any());
  return a;
}

}  // namespace

std::string key_unit(const std::string& key) {
  const std::string name = key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1);
  if (name == "froude") return "-";
  if (name == "gravity" || ends_with(name, "_mps2")) return "m/s^2";
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_mps", "m/s"}, {"_kgpm3", "kg/m^3"}, {"_kgpm", "kg/m"}, {"_deg", "deg"}, {"_radps", "rad/s"},
      {"_rad", "rad"}, {"_m", "m"}, {"_s", "s"}, {"_ms", "ms"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    if (ends_with(name, suffix)) return unit;
  }
  return "";
}

std::string key_label(const std::string& key) {
  const std::string unit = key_unit(key);
  return unit.empty() ? key : key + "  [" + unit + "]";
}

void read_generic_axes(ConfigReader& map, MapAxes& axes) {
  for (const char* classic : {"froude", "speed_mps", "angle_deg"}) {
    if (map.has(classic)) {
      map.fail(classic, "give either map.axes or map.froude / map.speed_mps with map.angle_deg, not both");
    }
  }
  const Json* list = map.raw("axes");
  const std::string path = map.path_of("axes");
  if (!list->is_array() || list->size() != 2) {
    throw ConfigError(path, path + " = " + json_brief(*list) +
                                ": must be a list of two axes [{\"key\", \"min\", \"max\", \"count\"}, {...}] (x, then y)");
  }
  axes.generic.clear();
  for (std::size_t k = 0; k < 2; ++k) {
    axes.generic.push_back(read_generic_axis((*list)[k], path + "[" + std::to_string(k) + "]"));
  }
  if (axes.generic[0].key == axes.generic[1].key) {
    throw ConfigError(path + "[1].key", path + "[1].key = \"" + axes.generic[1].key + "\": the two axes need different keys");
  }
  axes.froude = axes.generic[0].range;
  axes.angle_deg = axes.generic[1].range;
}

void read_map_gravities(const Json* value, MapAxes& axes) {
  axes.gravities_mps2.clear();
  axes.gravity_labels.clear();
  if (!value) {
    axes.gravities_mps2 = {9.81};
    axes.gravity_labels = {"earth"};
    return;
  }
  if (!value->is_array()) {  // a single gravity is accepted too
    axes.gravities_mps2 = {read_gravity(*value, "gravity")};
    axes.gravity_labels = {value->is_string() ? value->get<std::string>() : ""};
    return;
  }
  if (value->empty()) throw ConfigError("gravity", "gravity = []: must list at least one gravity");
  for (std::size_t k = 0; k < value->size(); ++k) {
    const Json& g = (*value)[k];
    axes.gravities_mps2.push_back(read_gravity(g, "gravity[" + std::to_string(k) + "]"));
    axes.gravity_labels.push_back(g.is_string() ? g.get<std::string>() : "");
  }
}

void read_map_axes(ConfigReader& map, double radius_m, MapAxes& axes) {
  read_froude_axis(map, radius_m, axes);
  ConfigReader angle = map.object("angle_deg");
  axes.angle_deg = read_axis(angle, Range::open_closed(0.0, 90.0, "deg"));
}

MapDebugOptions read_map_debug(ConfigReader& r) {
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

void check_cell_limit(const MapAxes& axes, bool force) {
  const double cells = static_cast<double>(axes.froude.count) * static_cast<double>(axes.angle_deg.count) *
                       static_cast<double>(axes.gravities_mps2.size());
  if (cells <= kMaxCellsWithoutForce || (force && cells <= kMaxCells)) return;
  std::ostringstream msg;
  if (axes.is_generic()) {
    msg << "map.axes[1].count x map.axes[0].count x gravity = ";
  } else {
    msg << "map.angle_deg.count x map." << (axes.speed_reference_gravity_mps2 > 0 ? "speed_mps" : "froude")
        << ".count x gravity = ";
  }
  msg << axes.angle_deg.count << " x " << axes.froude.count << " x "
      << axes.gravities_mps2.size() << " = " << cells << " cells: ";
  if (cells <= kMaxCells) {
    msg << "more than 1e7 cells needs --force";
  } else {
    msg << "at most 1e9 cells, even with --force (one map.csv row, one checkpoint line and one outcome per cell "
           "in memory: 1e9 cells are already about 200 GB of files)";
  }
  throw ConfigError("map", msg.str());
}

MapGrid map_grid(const MapAxes& axes) {
  return MapGrid(axes.gravities_mps2, axis_values(axes.froude), axis_values(axes.angle_deg));
}

Json axis_to_json(const AxisSpec& a) { return {{"min", a.min}, {"max", a.max}, {"count", a.count}}; }

Json map_axes_to_json(const MapAxes& axes) {
  if (axes.is_generic()) {
    Json list = Json::array();
    for (const GenericAxis& a : axes.generic) {
      Json j = axis_to_json(a.range);
      j["key"] = a.key;
      j["unit"] = key_unit(a.key);
      list.push_back(j);
    }
    return {{"axes", list}};
  }
  Json map = {{"froude", axis_to_json(axes.froude)}, {"angle_deg", axis_to_json(axes.angle_deg)}};
  if (axes.speed_reference_gravity_mps2 > 0) {
    Json v = axis_to_json(axes.speed_mps);
    v["reference_gravity"] = axes.speed_reference_gravity_mps2;
    map["speed_mps"] = v;
  }
  return map;
}

}  // namespace drft
