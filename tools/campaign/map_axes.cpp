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

}  // namespace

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
  msg << "map.angle_deg.count x map." << (axes.speed_reference_gravity_mps2 > 0 ? "speed_mps" : "froude")
      << ".count x gravity = " << axes.angle_deg.count << " x " << axes.froude.count << " x "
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
  Json map = {{"froude", axis_to_json(axes.froude)}, {"angle_deg", axis_to_json(axes.angle_deg)}};
  if (axes.speed_reference_gravity_mps2 > 0) {
    Json v = axis_to_json(axes.speed_mps);
    v["reference_gravity"] = axes.speed_reference_gravity_mps2;
    map["speed_mps"] = v;
  }
  return map;
}

}  // namespace drft
