#include "drft/solver/impact_config.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"
#include "drft/common/work_bounds.hpp"

namespace drft {

namespace {

std::string medium_label(const Medium& m) {
  return "medium \"" + m.name + "\"" + (m.file ? " (" + m.file->path_given + ")" : std::string());
}

}  // namespace

Projectile read_projectile(ConfigReader& r, const Medium& medium) {
  Projectile p;
  p.radius_m = r.number("radius_m", p.radius_m, Range::open(0.0, 100.0, "m"));
  const auto density = r.optional_number("density_kgpm3", Range::open(0.0, 1e6, "kg/m^3"));
  const auto mass = r.optional_number("mass_per_length_kgpm", Range::open(0.0, 1e9, "kg/m"));
  if (density && mass) {
    r.fail("mass_per_length_kgpm", "give either density_kgpm3 or mass_per_length_kgpm, not both (on the command line: --unset "
           "projectile.density_kgpm3 --set projectile.mass_per_length_kgpm=...)");
  }
  std::optional<ProjectileConvention> given_convention;
  if (r.has("mass_convention")) {
    given_convention = projectile_convention_from_string(
        r.choice("mass_convention", "per_metre", {"per_metre", "sphere_monolayer"}));
    if (!mass) {
      r.fail("mass_convention", "qualifies projectile.mass_per_length_kgpm, which is not given (with "
                                "density_kgpm3 the mass follows the medium's projectile_convention)");
    }
  }
  p.inertia_factor = r.number("inertia_factor", 0.5, Range::open_closed(0.0, 1.0));
  r.finish();

  const ProjectileConvention want = medium.projectile_convention;
  p.mass_convention = want;
  if (!mass) {
    // A material density: the mass in the medium's own convention (exact).
    p.density_kgpm3 = density.value_or(2500.0);
    p.mass_per_length_kgpm = projectile_mass(want, p.radius_m, p.density_kgpm3);
    p.mass_rule = want == ProjectileConvention::SphereMonolayer ? "4/3 pi R^3 density_kgpm3 (sphere_monolayer)"
                                                                : "pi R^2 density_kgpm3 (per_metre)";
    return p;
  }
  p.given_mass_per_length_kgpm = *mass;
  if (!given_convention) {
    if (want == ProjectileConvention::PerMetre) {
      p.given_mass_convention = ProjectileConvention::PerMetre;
      p.mass_per_length_kgpm = *mass;
      p.mass_rule = "as given (per_metre)";
      return p;
    }
    // A bare mass with a sphere-monolayer medium: which mass is it? Refuse to guess.
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.6g", convert_projectile_mass(*mass, ProjectileConvention::PerMetre,
                                                                   ProjectileConvention::SphereMonolayer, p.radius_m));
    r.fail("mass_per_length_kgpm",
           medium_label(medium) + " has projectile_convention \"sphere_monolayer\" (forces per monolayer of 2D "
           "spheres), so the projectile mass must be the sphere mass 4/3 pi R^3 rho_p; set "
           "projectile.mass_convention = \"sphere_monolayer\" if this is that mass, or \"per_metre\" if it is "
           "the disc mass per metre pi R^2 rho_p (it is then converted to 4/3 R m = " + std::string(buf) +
           " kg), or give projectile.density_kgpm3 instead");
  }
  p.given_mass_convention = *given_convention;
  p.mass_per_length_kgpm = convert_projectile_mass(*mass, *given_convention, want, p.radius_m);
  if (*given_convention == want) {
    p.mass_rule = std::string("as given (") + to_string(want) + ")";
  } else {
    p.mass_rule = want == ProjectileConvention::SphereMonolayer
                      ? "4/3 R mass_per_length_kgpm (per_metre -> sphere_monolayer)"
                      : "3/(4 R) mass_per_length_kgpm (sphere_monolayer -> per_metre)";
  }
  return p;
}

namespace {
ForceModelOptions read_integration(ConfigReader& r, SolverMethod method) {
  ForceModelOptions f;
  const std::string default_mode = method == SolverMethod::FixedRk4 ? "polygon" : "arc";
  f.mode = r.choice("mode", default_mode, {"arc", "polygon"}) == "arc" ? IntegrationMode::Arc
                                                                      : IntegrationMode::Polygon;
  f.order = static_cast<int>(r.integer("order", f.order, 1, 100));
  f.transition_order = static_cast<int>(r.integer("transition_order", f.transition_order, 1, 100));
  f.segments = static_cast<int>(r.integer("segments", f.segments, 3, 100000));
  f.v_reg = r.number("v_reg_scaled", f.v_reg, Range::closed(0.0, 1.0));
  f.adaptive_order = r.boolean("adaptive_order", f.adaptive_order);
  r.finish();
  return f;
}
}  // namespace

SolverOptions read_solver_options(ConfigReader& r) {
  SolverOptions s;
  const std::string m = r.choice("method", "bdf", {"bdf", "adams", "fixed_rk4"});
  s.method = m == "bdf" ? SolverMethod::Bdf : (m == "adams" ? SolverMethod::Adams : SolverMethod::FixedRk4);
  s.rtol = r.number("rtol", s.rtol, Range::open_closed(0.0, 0.1));
  s.atol_scaled = r.number("atol_scaled", s.atol_scaled, Range::open_closed(0.0, 0.1));
  s.max_steps = static_cast<long>(r.integer("max_steps", s.max_steps, 1, 1000000000));
  s.t_max_scaled = r.number("t_max_scaled", s.t_max_scaled, Range::open_closed(0.0, 1e6));
  s.dt_scaled = r.number("dt_scaled", s.dt_scaled, Range::open_closed(0.0, 1.0));
  s.max_step_scaled = r.number("max_step_scaled", s.max_step_scaled, Range::open_closed(0.0, 1e6));
  s.initial_step_scaled = r.number("initial_step_scaled", s.initial_step_scaled, Range::open_closed(0.0, 1.0));
  s.analytic_jacobian = r.choice("jacobian", "analytic", {"analytic", "difference_quotient"}) == "analytic";
  if (s.method == SolverMethod::FixedRk4) {
    check_bound({r.path_of("dt_scaled"), s.dt_scaled, s.t_max_scaled / s.dt_scaled,
                 "fixed steps over t_max_scaled " + short_number(s.t_max_scaled), kMaxFixedSteps,
                 "the clock would stop advancing; raise solver.dt_scaled"});
  }
  if (auto integ = r.optional_object("integration")) {
    s.integration = read_integration(*integ, s.method);
  } else {
    const Json empty = Json::object();
    ConfigReader e(empty, r.path_of("integration"));
    s.integration = read_integration(e, s.method);
  }
  r.finish();
  return s;
}

OutcomeOptions read_outcome_options(ConfigReader& r) {
  OutcomeOptions o;
  o.kappa = r.number("kappa", o.kappa, Range::open_closed(0.0, 1.0));
  o.rollout_travel_over_radius = r.number("rollout_travel_over_radius", o.rollout_travel_over_radius,
                                          Range::closed(0.0, 1e6));
  o.rest_speed_scaled = r.number("rest_speed_scaled", o.rest_speed_scaled, Range::open_closed(0.0, 10.0));
  o.ricochet_min_apex_over_radius =
      r.number("ricochet_min_apex_over_radius", o.ricochet_min_apex_over_radius, Range::closed(0.0, 1e3));
  r.finish();
  return o;
}

OutputOptions read_output_options(ConfigReader& r) {
  OutputOptions o;
  o.trajectory = r.boolean("trajectory", o.trajectory);
  o.sample_every_scaled = r.number("sample_every_scaled", o.sample_every_scaled, Range::open_closed(0.0, 1e3));
  o.max_rows = static_cast<double>(r.integer("max_rows", static_cast<long long>(o.max_rows), 1, 100000000));
  r.finish();
  return o;
}

LaunchSpec read_launch(ConfigReader& r, double g, double radius_m) {
  LaunchSpec l;
  const auto fr = r.optional_number("froude", Range::open_closed(0.0, 1000.0));
  const auto v = r.optional_number("speed_mps", Range::open_closed(0.0, 1e4, "m/s"));
  if (fr && v) r.fail("speed_mps", "give either froude or speed_mps, not both (on the command line: --unset launch.froude "
                                      "--set launch.speed_mps=...)");
  if (!fr && !v) r.fail("froude", "required: launch.froude or launch.speed_mps");
  l.froude = fr ? *fr : froude(*v, g, radius_m);
  l.angle_rad = deg_to_rad(r.require_number("angle_deg", Range::open_closed(0.0, 90.0, "deg")));
  l.height_over_radius = r.number("height_over_radius", 0.0, Range::closed(0.0, 1e4));
  const double spin = r.number("spin_radps", 0.0, Range::closed(-1e6, 1e6, "rad/s"));
  l.spin_scaled = spin * time_scale(g, radius_m);
  r.finish();
  return l;
}

void check_trajectory_rows(const ImpactSpec& spec) {
  if (!spec.output.trajectory) return;
  const double t_max = spec.solver.t_max_scaled, every = spec.output.sample_every_scaled;
  check_bound({"output.sample_every_scaled", every, std::floor(t_max / every) + 1.0,
               "trajectory rows over t_max_scaled " + short_number(t_max), spec.output.max_rows,
               "raise output.max_rows or sample less often"});
}

ImpactSpec read_impact_config(const Json& root, const std::string& config_dir) {
  ConfigReader r(root, "");
  ImpactSpec spec;
  r.string("description", "");
  const Json* g = r.raw("gravity");
  spec.gravity_mps2 = g ? read_gravity(*g, "gravity") : 9.81;
  const Json* med = r.raw("medium");
  spec.medium = resolve_medium(med ? *med : Json("generic_li2013"), "medium", config_dir);
  if (auto p = r.optional_object("projectile")) {
    spec.projectile = read_projectile(*p, spec.medium);
  } else {
    const Json empty = Json::object();
    ConfigReader e(empty, "projectile");
    spec.projectile = read_projectile(e, spec.medium);
  }
  ConfigReader launch = r.object("launch");
  spec.launch = read_launch(launch, spec.gravity_mps2, spec.projectile.radius_m);
  const Json empty = Json::object();
  auto solver = r.optional_object("solver");
  ConfigReader solver_r = solver ? *solver : ConfigReader(empty, "solver");
  spec.solver = read_solver_options(solver_r);
  auto outcome = r.optional_object("outcome");
  ConfigReader outcome_r = outcome ? *outcome : ConfigReader(empty, "outcome");
  spec.outcome = read_outcome_options(outcome_r);
  auto output = r.optional_object("output");
  ConfigReader output_r = output ? *output : ConfigReader(empty, "output");
  spec.output = read_output_options(output_r);
  r.finish();
  check_trajectory_rows(spec);
  return spec;
}

Json projectile_to_json(const Projectile& p) {
  return {{"radius_m", p.radius_m}, {"mass_per_length_kgpm", p.mass_per_length_kgpm},
          {"mass_convention", to_string(p.mass_convention)}, {"inertia_factor", p.inertia_factor}};
}

Json projectile_mass_json(const Projectile& p, const Medium& medium) {
  Json j = {{"mass_per_length_kgpm", p.mass_per_length_kgpm},
            {"mass_convention", to_string(p.mass_convention)},
            {"medium_projectile_convention", to_string(medium.projectile_convention)},
            {"rule", p.mass_rule},
            {"density_kgpm3", p.density_kgpm3 > 0 ? Json(p.density_kgpm3) : Json(nullptr)},
            {"given_mass_per_length_kgpm",
             p.given_mass_per_length_kgpm > 0 ? Json(p.given_mass_per_length_kgpm) : Json(nullptr)},
            {"given_mass_convention",
             p.given_mass_per_length_kgpm > 0 ? Json(to_string(p.given_mass_convention)) : Json(nullptr)}};
  return j;
}

Json solver_options_to_json(const SolverOptions& s) {
  return {{"method", to_string(s.method)},
          {"rtol", s.rtol},
          {"atol_scaled", s.atol_scaled},
          {"max_steps", s.max_steps},
          {"t_max_scaled", s.t_max_scaled},
          {"dt_scaled", s.dt_scaled},
          {"max_step_scaled", s.max_step_scaled},
          {"initial_step_scaled", s.initial_step_scaled},
          {"jacobian", s.analytic_jacobian ? "analytic" : "difference_quotient"},
          {"integration",
           {{"mode", s.integration.mode == IntegrationMode::Arc ? "arc" : "polygon"},
            {"order", s.integration.order},
            {"transition_order", s.integration.transition_order},
            {"adaptive_order", s.integration.adaptive_order},
            {"segments", s.integration.segments},
            {"v_reg_scaled", s.integration.v_reg}}}};
}

Json outcome_options_to_json(const OutcomeOptions& o) {
  return {{"kappa", o.kappa},
          {"rollout_travel_over_radius", o.rollout_travel_over_radius},
          {"rest_speed_scaled", o.rest_speed_scaled},
          {"ricochet_min_apex_over_radius", o.ricochet_min_apex_over_radius}};
}

Json impact_spec_to_json(const ImpactSpec& spec) {
  const double tscale = time_scale(spec.gravity_mps2, spec.projectile.radius_m);
  return {{"gravity", spec.gravity_mps2},
          {"projectile", projectile_to_json(spec.projectile)},
          {"medium", medium_to_json(spec.medium)},
          {"launch",
           {{"froude", spec.launch.froude},
            {"angle_deg", rad_to_deg(spec.launch.angle_rad)},
            {"height_over_radius", spec.launch.height_over_radius},
            {"spin_radps", spec.launch.spin_scaled / tscale}}},
          {"solver", solver_options_to_json(spec.solver)},
          {"outcome", outcome_options_to_json(spec.outcome)},
          {"output",
           {{"trajectory", spec.output.trajectory},
            {"sample_every_scaled", spec.output.sample_every_scaled},
            {"max_rows", spec.output.max_rows}}}};
}

}  // namespace drft
