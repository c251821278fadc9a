#include "drft/solver/map_spec.hpp"

#include <cmath>
#include <sstream>

#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/solver/map_cells.hpp"
#include "drft/solver/medium.hpp"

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

// A generic map: the cells' base config (launch and output are the cells', as in `drft run`).
void read_cell_base(ConfigReader& r, const Json& root, const std::string& config_dir, MapSpec& spec) {
  r.raw("launch");
  r.raw("output");
  spec.config_dir = config_dir;
  spec.cell_base = root;
  spec.cell_base.erase("map");
  spec.cell_base.erase("gravity");
  const Json* g = root.contains("gravity") ? &root["gravity"] : nullptr;
  spec.gravity_values.clear();
  if (g == nullptr) spec.gravity_values.push_back("earth");
  else if (g->is_array()) spec.gravity_values.assign(g->begin(), g->end());
  else spec.gravity_values.push_back(*g);
  const bool medium_key = spec.generic[0].key.rfind("medium.", 0) == 0 || spec.generic[1].key.rfind("medium.", 0) == 0;
  if (medium_key && !(root.contains("medium") && root["medium"].is_object())) {
    // A medium given by name or path is inlined (its file as read) so that its fields can be set.
    const std::string& file = spec.base.medium.source;
    spec.cell_base["medium"] = file.empty() ? medium_to_json(spec.base.medium) : load_json_file(file);
  }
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
  if (map.has("axes")) {
    read_generic_axes(map, spec);
    read_cell_base(r, root, config_dir, spec);
  } else {
    read_map_axes(map, spec.base.projectile.radius_m, spec);
  }
  ConfigReader refine = sub_or_empty(map, "refine", empty);
  spec.refine = read_refine(refine);
  ConfigReader debug = sub_or_empty(map, "debug", empty);
  spec.debug = read_map_debug(debug);
  map.finish();
  r.finish();
  check_cell_limit(spec, force);
  if (spec.is_generic()) check_generic_cells(spec);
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
  Json out = {{"gravity", gravity},
          {"gravity_labels", spec.gravity_labels},
          {"projectile", projectile_to_json(spec.base.projectile)},
          {"medium", medium_to_json(spec.base.medium)},
          {"solver", solver_options_to_json(spec.base.solver)},
          {"outcome", outcome_options_to_json(spec.base.outcome)},
          {"map", map}};
  if (spec.is_generic()) out["cell_base"] = spec.cell_base;
  return out;
}

}  // namespace drft
