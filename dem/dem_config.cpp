#include "drft/dem/dem_config.hpp"

#include "drft/dem/dem_map.hpp"

#include <cstdio>
#include <filesystem>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::dem {

namespace {

std::string resolve_path(const std::string& p, const std::string& dir) {
  const std::filesystem::path path(p);
  if (path.is_absolute() || dir.empty()) return p;
  return (std::filesystem::path(dir) / path).lexically_normal().string();
}

ContactParams read_contact(ConfigReader& root, nlohmann::json& resolved) {
  ContactParams c;
  if (auto r = root.optional_object("contact")) c = read_contact_params(*r);
  make_contact_law(c);  // combination checks
  resolved["contact"] = to_json(c);
  return c;
}

SettleSpec read_settle(ConfigReader& r, SettleSpec s) {
  s.ke_fraction = r.number("ke_fraction", s.ke_fraction, Range::open(0.0, 1.0));
  s.min_time_s = r.number("min_time_s", s.min_time_s, Range::non_negative("s"));
  s.max_time_s = r.number("max_time_s", s.max_time_s, Range::positive("s"));
  s.check_every_s = r.number("check_every_s", s.check_every_s, Range::non_negative("s"));
  r.finish();
  return s;
}

// max_steps: time.max_steps, or nullptr where the key does not apply (a DEM map).
void read_time(ConfigReader& root, double& dt, double& steps_per_contact, bool& allow_coarse, double* max_steps,
               nlohmann::json& resolved) {
  if (auto r = root.optional_object("time")) {
    dt = r->number("dt_s", dt, Range::non_negative("s"));
    steps_per_contact = r->number("steps_per_contact", steps_per_contact, Range::closed(5.0, 1e5));
    allow_coarse = r->boolean("allow_coarse_dt", allow_coarse);
    if (max_steps != nullptr) {
      *max_steps = static_cast<double>(r->integer("max_steps", static_cast<long long>(*max_steps), 1, 1000000000000LL));
    }
    r->finish();
  }
  resolved["time"] = {{"dt_s", dt}, {"steps_per_contact", steps_per_contact}, {"allow_coarse_dt", allow_coarse}};
  if (max_steps != nullptr) resolved["time"]["max_steps"] = *max_steps;
}

OutputSpec read_output(ConfigReader& root, nlohmann::json& resolved, int default_every) {
  OutputSpec o;
  o.sample_every_steps = default_every;
  if (auto r = root.optional_object("output")) {
    o.sample_every_steps = static_cast<int>(r->integer("sample_every_steps", o.sample_every_steps, 1, 1000000));
    o.frame_every_s = r->number("frame_every_s", 0.0, Range::non_negative("s"));
    const std::string f = r->choice("frames", "both", {"both", "dump", "vtk", "none"});
    o.frames = f == "dump" ? FrameFormat::Dump : f == "vtk" ? FrameFormat::Vtk : f == "none" ? FrameFormat::None
                                                                                          : FrameFormat::Both;
    o.limits.max_rows = static_cast<double>(r->integer("max_rows", static_cast<long long>(o.limits.max_rows), 1, 100000000));
    o.limits.max_frames = static_cast<double>(r->integer("max_frames", static_cast<long long>(o.limits.max_frames), 1, 1000000));
    r->finish();
  }
  const char* names[] = {"none", "dump", "vtk", "both"};
  resolved["output"] = {{"sample_every_steps", o.sample_every_steps}, {"frame_every_s", o.frame_every_s},
                        {"frames", names[static_cast<int>(o.frames)]}, {"max_rows", o.limits.max_rows},
                        {"max_frames", o.limits.max_frames}};
  return o;
}

std::optional<double> read_optional_gravity(ConfigReader& root, nlohmann::json& resolved) {
  const Json* g = root.raw("gravity");
  if (g == nullptr) return std::nullopt;
  const double v = read_gravity(*g, root.path_of("gravity"));
  resolved["gravity_mps2"] = v;
  return v;
}

SettleSpec relax_defaults() {
  SettleSpec s;
  s.ke_fraction = 1e-4;
  s.max_time_s = 2.0;
  return s;
}

}  // namespace

nlohmann::json to_json(const SettleSpec& s) {
  return {{"ke_fraction", s.ke_fraction}, {"min_time_s", s.min_time_s}, {"max_time_s", s.max_time_s},
          {"check_every_s", s.check_every_s}};
}

ImpactOutcomeOptions read_impact_outcome(ConfigReader& r) {
  ImpactOutcomeOptions o;
  o.kappa = r.number("kappa", o.kappa, Range::open_closed(0.0, 1.0));
  o.rollout_travel_over_radius = r.number("rollout_travel_over_radius", o.rollout_travel_over_radius, Range::closed(0.0, 1e3));
  o.rest_rule = parse_rest_rule(r.choice("rest_rule", to_string(o.rest_rule), {"excursion", "speed"}));
  o.rest_window_scaled = r.number("rest_window_scaled", o.rest_window_scaled, Range::open_closed(0.0, 1e3));
  o.rest_excursion_over_radius = r.number("rest_excursion_over_radius", o.rest_excursion_over_radius, Range::open_closed(0.0, 10.0));
  o.rest_rotation_rad = r.number("rest_rotation_rad", o.rest_rotation_rad, Range::open_closed(0.0, 100.0, "rad"));
  o.rest_speed_scaled = r.number("rest_speed_scaled", o.rest_speed_scaled, Range::open_closed(0.0, 10.0));
  o.rest_dwell_scaled = r.number("rest_dwell_scaled", o.rest_dwell_scaled, Range::closed(0.0, 1e3));
  o.ricochet_min_apex_over_radius = r.number("ricochet_min_apex_over_radius", o.ricochet_min_apex_over_radius, Range::closed(0.0, 1e3));
  o.t_max_scaled = r.number("t_max_scaled", o.t_max_scaled, Range::open_closed(0.0, 1e6));
  r.finish();
  return o;
}

nlohmann::json to_json(const ImpactOutcomeOptions& o) {
  return {{"kappa", o.kappa},
          {"rollout_travel_over_radius", o.rollout_travel_over_radius},
          {"rest_rule", to_string(o.rest_rule)},
          {"rest_window_scaled", o.rest_window_scaled},
          {"rest_excursion_over_radius", o.rest_excursion_over_radius},
          {"rest_rotation_rad", o.rest_rotation_rad},
          {"rest_speed_scaled", o.rest_speed_scaled},
          {"rest_dwell_scaled", o.rest_dwell_scaled},
          {"ricochet_min_apex_over_radius", o.ricochet_min_apex_over_radius},
          {"t_max_scaled", o.t_max_scaled}};
}

BedJob read_bed_job(const nlohmann::json& root_json, const std::string& dir) {
  ConfigReader root(root_json, "");
  root.string("description", "");  // free text, for the reader of the file
  BedJob job;
  nlohmann::json& res = job.resolved;
  job.contact = read_contact(root, res);
  DepositSpec& d = job.deposit;
  d.gravity_mps2 = read_optional_gravity(root, res).value_or(9.81);
  res["gravity_mps2"] = d.gravity_mps2;
  d.seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0, 1LL << 62));
  res["seed"] = d.seed;
  if (auto g = root.optional_object("grains")) {
    d.grain_count = static_cast<int>(g->integer("count", d.grain_count, 1, 10000000));
    // Checked before the box that depends on it: a diameter in millimetres typed as metres (2.4 for
    // 2.4 mm) must be named as the diameter's error, not as a box too narrow for it.
    d.mean_diameter_m = g->number("mean_diameter_m", d.mean_diameter_m, Range::open_closed(0.0, 1.0, "m"));
    d.polydispersity = g->number("polydispersity", d.polydispersity, {0.0, 0.9, false, false, ""});
    d.density_kgpm3 = g->number("density_kgpm3", d.density_kgpm3, Range::open(0.0, 1e6, "kg/m^3"));
    d.mass_model = parse_mass_model(g->choice("mass_model", "slab", {"slab", "disc", "sphere"}));
    if (g->has("thickness_m")) {
      if (d.mass_model != MassModel::Slab) g->fail("thickness_m", "only with grains.mass_model \"slab\"");
      d.thickness_m = g->number("thickness_m", 0.0, Range::open(0.0, 10.0, "m"));
    }
    d.inertia_factor = g->number("inertia_factor", d.inertia_factor, Range::open_closed(0.0, 1.0));
    g->finish();
  }
  res["grains"] = {{"count", d.grain_count}, {"mean_diameter_m", d.mean_diameter_m},
                   {"polydispersity", d.polydispersity}, {"density_kgpm3", d.density_kgpm3},
                   {"mass_model", to_string(d.mass_model)}, {"inertia_factor", d.inertia_factor}};
  if (d.mass_model == MassModel::Slab) {
    res["grains"]["thickness_m"] = d.thickness_m > 0.0 ? Json(d.thickness_m) : Json("mean grain diameter");
  }
  if (auto b = root.optional_object("box")) {
    d.width_m = b->number("width_m", d.width_m, Range::open(0.0, 1e3, "m"));
    b->finish();
  }
  if (d.width_m < 4.0 * d.mean_diameter_m * (1.0 + d.polydispersity)) {
    char rule[160];
    std::snprintf(rule, sizeof rule, ": must be at least 4 largest grain diameters, 4 x %.4g m x (1 + %.3g) = %.4g m",
                  d.mean_diameter_m, d.polydispersity, 4.0 * d.mean_diameter_m * (1.0 + d.polydispersity));
    throw ConfigError("box.width_m", "box.width_m = " + json_brief(Json(d.width_m)) + rule);
  }
  res["box"] = {{"width_m", d.width_m}};
  if (auto s = root.optional_object("settle")) d.settle = read_settle(*s, d.settle);
  res["settle"] = to_json(d.settle);
  if (auto im = root.optional_object("import")) {
    job.import_path = resolve_path(im->require_string("path"), dir);
    job.import_options.format =
        parse_import_format(im->choice("format", "auto", {"auto", "lammps_dump", "lammps_data", "table"}));
    im->finish();
    job.import_options.mass_model = d.mass_model;
    job.import_options.thickness_m = d.thickness_m;
    job.import_options.density_kgpm3 = d.density_kgpm3;
    job.import_options.inertia_factor = d.inertia_factor;
    job.import_options.gravity_mps2 = d.gravity_mps2;
    res["import"] = {{"path", job.import_path}};
  }
  if (auto rg = root.optional_object("regravitate")) {
    RelaxSpec rs;
    const Json* g = rg->raw("gravity");
    if (g == nullptr) rg->fail("gravity", "required (preset name or m/s^2)");
    rs.gravity_mps2 = read_gravity(*g, rg->path_of("gravity"));
    rs.settle = relax_defaults();
    if (auto s = rg->optional_object("relax")) rs.settle = read_settle(*s, rs.settle);
    rg->finish();
    job.regravitate = rs;
    res["regravitate"] = {{"gravity_mps2", rs.gravity_mps2}, {"relax", to_json(rs.settle)}};
  }
  double max_steps = DemLimits{}.max_steps;
  read_time(root, d.dt_s, d.steps_per_contact, d.allow_coarse_dt, &max_steps, res);
  job.output = read_output(root, res, 10);
  job.output.limits.max_steps = max_steps;
  job.bed_file = root.string("bed_file", job.bed_file);
  res["bed_file"] = job.bed_file;
  root.finish();
  return job;
}

namespace {

// `freeze`: frozen grains (simulation.hpp FreezeOptions); absent: off.
FreezeOptions read_freeze(ConfigReader& root, nlohmann::json& res) {
  FreezeOptions f;
  if (auto r = root.optional_object("freeze")) {
    f.enabled = r->boolean("enabled", true);
    f.speed_scaled = r->number("speed_scaled", f.speed_scaled, Range::open_closed(0.0, 10.0));
    f.accel_over_g = r->number("accel_over_g", f.accel_over_g, Range::open_closed(0.0, 10.0));
    f.force_change = r->number("force_change", f.force_change, Range::open_closed(0.0, 100.0));
    f.check_every_steps = static_cast<int>(r->integer("check_every_steps", f.check_every_steps, 1, 100000));
    f.quiet_checks = static_cast<int>(r->integer("quiet_checks", f.quiet_checks, 1, 255));
    f.at_start = r->boolean("at_start", f.at_start);
    f.body_margin_radii = r->number("body_margin_radii", f.body_margin_radii, Range::closed(0.0, 100.0));
    r->finish();
  }
  res["freeze"] = {{"enabled", f.enabled},
                   {"speed_scaled", f.speed_scaled},
                   {"accel_over_g", f.accel_over_g},
                   {"force_change", f.force_change},
                   {"check_every_steps", f.check_every_steps},
                   {"quiet_checks", f.quiet_checks},
                   {"at_start", f.at_start}};
  if (f.body_margin_radii > 0.0) res["freeze"]["body_margin_radii"] = f.body_margin_radii;  // (older maps' fingerprints)
  return f;
}

void read_projectile(ConfigReader& root, ProjectileSpec& p, nlohmann::json& res) {
  if (auto r = root.optional_object("projectile")) {
    p.radius_m = r->number("radius_m", p.radius_m, Range::open(0.0, 100.0, "m"));
    p.density_kgpm3 = r->number("density_kgpm3", p.density_kgpm3, Range::open(0.0, 1e6, "kg/m^3"));
    p.inertia_factor = r->number("inertia_factor", p.inertia_factor, Range::open_closed(0.0, 1.0));
    r->finish();
  }
  res["projectile"] = {{"radius_m", p.radius_m}, {"density_kgpm3", p.density_kgpm3}, {"inertia_factor", p.inertia_factor}};
}

void read_bed_ref(ConfigReader& root, const std::string& dir, std::string& bed_path, std::string& bed_path_given,
                  std::optional<double>& gravity, SettleSpec& relax, nlohmann::json& res) {
  bed_path_given = root.require_string("bed");
  bed_path = resolve_path(bed_path_given, dir);
  res["bed"] = bed_path;
  gravity = read_optional_gravity(root, res);
  relax = relax_defaults();
  if (auto s = root.optional_object("relax")) relax = read_settle(*s, relax);
  res["relax"] = to_json(relax);
}

}  // namespace

ImpactJob read_impact_job(const nlohmann::json& root_json, const std::string& dir) {
  ConfigReader root(root_json, "");
  root.string("description", "");  // free text, for the reader of the file
  ImpactJob job;
  nlohmann::json& res = job.resolved;
  job.contact = read_contact(root, res);
  read_bed_ref(root, dir, job.bed_path, job.bed_path_given, job.gravity_mps2, job.relax, res);
  ImpactSpec& s = job.impact;
  read_projectile(root, s.projectile, res);
  ConfigReader l = root.object("launch");
  s.launch.froude = l.optional_number("froude", Range::open(0.0, 1e4));
  s.launch.speed_mps = l.optional_number("speed_mps", Range::open(0.0, 1e4, "m/s"));
  if (s.launch.froude.has_value() == s.launch.speed_mps.has_value()) {
    l.fail(s.launch.froude ? "speed_mps" : "froude",
           s.launch.froude ? "give exactly one of launch.froude and launch.speed_mps (on the command line: --unset "
                             "launch.froude --set launch.speed_mps=...)"
                           : "give exactly one of launch.froude and launch.speed_mps");
  }
  s.launch.angle_rad = deg_to_rad(l.number("angle_deg", 45.0, Range::open_closed(0.0, 90.0, "deg")));
  s.launch.height_over_radius = l.number("height_over_radius", 0.0, Range::closed(0.0, 1e3));
  s.launch.x_m = l.optional_number("x_m", Range::any("m"));
  s.launch.spin_radps = l.number("spin_radps", 0.0, Range::any("rad/s"));
  l.finish();
  res["launch"] = {{"angle_deg", rad_to_deg(s.launch.angle_rad)},
                   {"height_over_radius", s.launch.height_over_radius}, {"spin_radps", s.launch.spin_radps}};
  if (s.launch.froude) res["launch"]["froude"] = *s.launch.froude;
  if (s.launch.speed_mps) res["launch"]["speed_mps"] = *s.launch.speed_mps;
  if (s.launch.x_m) res["launch"]["x_m"] = *s.launch.x_m;
  s.outcome = ImpactOutcomeOptions{};
  if (auto r = root.optional_object("outcome")) s.outcome = read_impact_outcome(*r);
  res["outcome"] = to_json(s.outcome);
  double max_steps = DemLimits{}.max_steps;
  read_time(root, s.dt_s, s.steps_per_contact, s.allow_coarse_dt, &max_steps, res);
  s.freeze = read_freeze(root, res);
  job.output = read_output(root, res, 10);
  job.output.limits.max_steps = max_steps;
  s.sample_every_steps = job.output.sample_every_steps;
  root.finish();
  return job;
}

IntrudeJob read_intrude_job(const nlohmann::json& root_json, const std::string& dir) {
  ConfigReader root(root_json, "");
  root.string("description", "");  // free text, for the reader of the file
  IntrudeJob job;
  nlohmann::json& res = job.resolved;
  job.contact = read_contact(root, res);
  read_bed_ref(root, dir, job.bed_path, job.bed_path_given, job.gravity_mps2, job.relax, res);
  job.plate = root.choice("body", "plate", {"plate", "disc"}) == "plate";
  res["body"] = job.plate ? "plate" : "disc";
  double dt = 0.0, spc = 30.0;
  bool coarse = false;
  if (job.plate) {
    PlateSpec& p = job.plate_spec;
    ConfigReader r = root.object("plate");
    p.length_m = r.number("length_m", p.length_m, Range::open(0.0, 100.0, "m"));
    p.half_thickness_m = r.number("half_thickness_m", p.half_thickness_m, Range::closed(0.0, 1.0, "m"));
    p.beta_rad = deg_to_rad(r.number("beta_deg", 0.0, Range::closed(-90.0, 90.0, "deg")));
    p.gamma_rad = deg_to_rad(r.number("gamma_deg", 90.0, Range::closed(-90.0, 90.0, "deg")));
    p.speed_mps = r.number("speed_mps", p.speed_mps, Range::open(0.0, 1e3, "m/s"));
    p.x_m = r.optional_number("x_m", Range::any("m"));
    p.start_depth_m = r.optional_number("start_depth_m", Range::any("m"));
    p.travel_m = r.number("travel_m", p.travel_m, Range::open(0.0, 100.0, "m"));
    r.finish();
    res["plate"] = {{"length_m", p.length_m}, {"half_thickness_m", p.half_thickness_m},
                    {"beta_deg", rad_to_deg(p.beta_rad)}, {"gamma_deg", rad_to_deg(p.gamma_rad)},
                    {"speed_mps", p.speed_mps}, {"travel_m", p.travel_m}};
    if (p.x_m) res["plate"]["x_m"] = *p.x_m;
    if (p.start_depth_m) res["plate"]["start_depth_m"] = *p.start_depth_m;
  } else {
    DiscIntrusionSpec& d = job.disc_spec;
    ConfigReader r = root.object("disc");
    d.radius_m = r.number("radius_m", d.radius_m, Range::open(0.0, 100.0, "m"));
    d.gamma_rad = deg_to_rad(r.number("gamma_deg", 90.0, Range::closed(-180.0, 180.0, "deg")));
    d.speed_mps = r.number("speed_mps", d.speed_mps, Range::open(0.0, 1e3, "m/s"));
    d.spin_radps = r.number("spin_radps", 0.0, Range::any("rad/s"));
    d.x_m = r.optional_number("x_m", Range::any("m"));
    d.start_depth_m = r.optional_number("start_depth_m", Range::any("m"));
    d.travel_m = r.number("travel_m", d.travel_m, Range::open(0.0, 100.0, "m"));
    r.finish();
    res["disc"] = {{"radius_m", d.radius_m}, {"gamma_deg", rad_to_deg(d.gamma_rad)}, {"speed_mps", d.speed_mps},
                   {"spin_radps", d.spin_radps}, {"travel_m", d.travel_m}};
    if (d.x_m) res["disc"]["x_m"] = *d.x_m;
    if (d.start_depth_m) res["disc"]["start_depth_m"] = *d.start_depth_m;
  }
  if (auto f = root.optional_object("fit")) {
    const double lo = f->require_number("depth_min_m", Range::any("m"));
    const double hi = f->require_number("depth_max_m", Range::any("m"));
    if (!(hi > lo)) f->fail("depth_max_m", "must be > fit.depth_min_m");
    f->finish();
    job.fit_depth_m = std::make_pair(lo, hi);
    res["fit"] = {{"depth_min_m", lo}, {"depth_max_m", hi}};
  }
  double max_steps = DemLimits{}.max_steps;
  read_time(root, dt, spc, coarse, &max_steps, res);
  job.output = read_output(root, res, 100);
  job.output.limits.max_steps = max_steps;
  job.plate_spec.dt_s = job.disc_spec.dt_s = dt;
  job.plate_spec.steps_per_contact = job.disc_spec.steps_per_contact = spc;
  job.plate_spec.allow_coarse_dt = job.disc_spec.allow_coarse_dt = coarse;
  job.plate_spec.sample_every_steps = job.disc_spec.sample_every_steps = job.output.sample_every_steps;
  root.finish();
  return job;
}

namespace {

// A map's bed path, absolute: the map's fingerprint (and so --resume) must not depend on the
// directory the command was run from or on how the config's path was spelled.
std::string map_bed_path(const std::string& p, const std::string& dir) {
  return std::filesystem::absolute(resolve_path(p, dir)).lexically_normal().string();
}

void read_map_bed(ConfigReader& root, const std::string& dir, DemMapSpec& spec) {
  const Json* bed = root.raw("bed");
  if (bed == nullptr) root.fail("bed", "required: a bed file, or {\"config\": a drft dem bed config}");
  if (bed->is_string()) {
    spec.bed_path_given = bed->get<std::string>();
    spec.bed_path = map_bed_path(spec.bed_path_given, dir);
    spec.resolved["bed"] = spec.bed_path;
    return;
  }
  if (!bed->is_object()) root.fail("bed", "must be a bed file name or {\"config\": a drft dem bed config}");
  ConfigReader b = root.object("bed");
  spec.bed_path_given = b.require_string("config");
  spec.bed_config_path = map_bed_path(spec.bed_path_given, dir);
  b.finish();
  spec.resolved["bed"] = {{"config", spec.bed_config_path}};
}

void read_map_launch(ConfigReader& root, ImpactLaunch& l, nlohmann::json& res) {
  if (auto r = root.optional_object("launch")) {
    l.height_over_radius = r->number("height_over_radius", 0.0, Range::closed(0.0, 1e3));
    l.x_m = r->optional_number("x_m", Range::any("m"));
    l.spin_radps = r->number("spin_radps", 0.0, Range::any("rad/s"));
    r->finish();
  }
  res["launch"] = {{"height_over_radius", l.height_over_radius}, {"spin_radps", l.spin_radps}};
  if (l.x_m) res["launch"]["x_m"] = *l.x_m;
}

void read_positions(ConfigReader& map, DemMapSpec& spec) {
  if (auto p = map.optional_object("positions")) {
    spec.positions = static_cast<int>(p->integer("count", spec.positions, 1, 100));
    spec.position_spacing_grain_diameters =
        p->number("spacing_grain_diameters", spec.position_spacing_grain_diameters, Range::closed(0.0, 1e4));
    p->finish();
  }
}

void read_map_output(ConfigReader& root, DemMapSpec& spec) {
  spec.collapse_cases = {{5, 20}, {5, 45}, {5, 70}, {24, 20}, {24, 45}, {24, 70}};
  if (auto o = root.optional_object("output")) {
    spec.impact.sample_every_steps =
        static_cast<int>(o->integer("sample_every_steps", spec.impact.sample_every_steps, 1, 1000000));
    spec.case_trajectories = o->boolean("case_trajectories", spec.case_trajectories);
    if (const Json* cc = o->raw("collapse_cases")) {
      const std::string path = o->path_of("collapse_cases");
      if (!cc->is_array()) o->fail("collapse_cases", "must be a list of [froude, angle_deg] pairs");
      spec.collapse_cases.clear();
      for (std::size_t k = 0; k < cc->size(); ++k) {
        const std::string p = path + "[" + std::to_string(k) + "]";
        const Json& c = (*cc)[k];
        if (!c.is_array() || c.size() != 2) throw ConfigError(p, p + " = " + json_brief(c) + ": must be [froude, angle_deg]");
        spec.collapse_cases.push_back({ConfigReader::check_number(c[0], p + "[0]", Range::open_closed(0.0, 1e3)),
                                       ConfigReader::check_number(c[1], p + "[1]", Range::open_closed(0.0, 90.0, "deg"))});
      }
    }
    o->finish();
  }
  spec.resolved["output"] = {{"sample_every_steps", spec.impact.sample_every_steps},
                             {"case_trajectories", spec.case_trajectories},
                             {"collapse_cases", spec.collapse_cases}};
}

}  // namespace

DemMapSpec read_dem_map_config(const nlohmann::json& root_json, const std::string& dir, bool force) {
  ConfigReader root(root_json, "");
  DemMapSpec spec;
  nlohmann::json& res = spec.resolved;
  root.string("description", "");
  spec.contact = read_contact(root, res);
  read_map_bed(root, dir, spec);
  read_projectile(root, spec.impact.projectile, res);
  read_map_gravities(root.raw("gravity"), spec);
  res["gravity"] = spec.gravities_mps2;
  res["gravity_labels"] = spec.gravity_labels;
  ConfigReader map = root.object("map");
  read_map_axes(map, spec.impact.projectile.radius_m, spec);
  read_positions(map, spec);
  if (auto d = map.optional_object("debug")) spec.debug = read_map_debug(*d);
  map.finish();
  res["map"] = map_axes_to_json(spec);
  res["map"]["positions"] = {{"count", spec.positions}, {"spacing_grain_diameters", spec.position_spacing_grain_diameters}};
  read_map_launch(root, spec.impact.launch, res);
  spec.relax = relax_defaults();
  if (auto s = root.optional_object("relax")) spec.relax = read_settle(*s, spec.relax);
  res["relax"] = to_json(spec.relax);
  if (auto r = root.optional_object("outcome")) spec.impact.outcome = read_impact_outcome(*r);
  res["outcome"] = to_json(spec.impact.outcome);
  read_time(root, spec.impact.dt_s, spec.impact.steps_per_contact, spec.impact.allow_coarse_dt, nullptr, res);
  spec.impact.freeze = read_freeze(root, res);
  read_map_output(root, spec);
  root.finish();
  check_cell_limit(spec, force);
  return spec;
}

}  // namespace drft::dem
