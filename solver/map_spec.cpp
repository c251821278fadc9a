#include "drft/solver/map_spec.hpp"

#include <cmath>
#include <sstream>

#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/impact_config.hpp"

namespace drft {

namespace {

RefineOptions read_refine(ConfigReader& r) {
  RefineOptions o;
  o.mode = r.choice("mode", "full", {"full", "adaptive"}) == "full" ? RefineMode::Full : RefineMode::Adaptive;
  o.coarse_step = static_cast<long>(r.integer("coarse_step", o.coarse_step, 2, 1 << 20));
  if ((o.coarse_step & (o.coarse_step - 1)) != 0) r.fail("coarse_step", "must be a power of 2");
  r.finish();
  return o;
}

ConfigReader sub_or_empty(ConfigReader& r, const std::string& key, const Json& empty) {
  auto o = r.optional_object(key);
  return o ? *o : ConfigReader(empty, r.path_of(key));
}

}  // namespace

MapSpec read_map_config(const Json& root, const std::string& config_dir, bool force) {
  ConfigReader r(root, "");
  MapSpec spec;
  const Json empty = Json::object();
  r.string("description", "");
  read_map_gravities(r.raw("gravity"), spec);
  const Json* med = r.raw("medium");
  spec.base.medium = resolve_medium(med ? *med : Json("generic_li2013"), "medium", config_dir);
  ConfigReader proj = sub_or_empty(r, "projectile", empty);
  spec.base.projectile = read_projectile(proj, spec.base.medium);
  ConfigReader solver = sub_or_empty(r, "solver", empty);
  spec.base.solver = read_solver_options(solver);
  ConfigReader outcome = sub_or_empty(r, "outcome", empty);
  spec.base.outcome = read_outcome_options(outcome);
  spec.base.output.trajectory = false;
  spec.base.gravity_mps2 = spec.gravities_mps2.front();

  ConfigReader map = r.object("map");
  read_map_axes(map, spec.base.projectile.radius_m, spec);
  ConfigReader refine = sub_or_empty(map, "refine", empty);
  spec.refine = read_refine(refine);
  ConfigReader debug = sub_or_empty(map, "debug", empty);
  spec.debug = read_map_debug(debug);
  map.finish();
  r.finish();
  check_cell_limit(spec, force);
  return spec;
}

Json map_spec_to_json(const MapSpec& spec, bool with_debug) {
  Json gravity = Json::array();
  for (std::size_t k = 0; k < spec.gravities_mps2.size(); ++k) gravity.push_back(spec.gravities_mps2[k]);
  Json map = map_axes_to_json(spec);
  map["refine"] = {{"mode", to_string(spec.refine.mode)}, {"coarse_step", spec.refine.coarse_step}};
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
