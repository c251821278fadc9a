#include "drft/solver/impact_output.hpp"

#include <cmath>
#include <cstdio>

#include "drft/common/atomic_file.hpp"
#include "drft/common/metadata.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/impact_config.hpp"

namespace drft {

SiState to_si(double t_scaled, const ScaledState& s, double g, double R) {
  const double ts = time_scale(g, R), vs = velocity_scale(g, R);
  return {t_scaled * ts, s.x * R, s.z * R, s.phi, s.vx * vs, s.vz * vs, s.omega / ts};
}

namespace {
nlohmann::json state_json(double t_scaled, const ScaledState& s, double g, double R) {
  const SiState si = to_si(t_scaled, s, g, R);
  return {{"t_s", si.t_s},         {"t_scaled", t_scaled},        {"x_m", si.x_m},
          {"z_m", si.z_m},         {"phi_rad", si.phi_rad},       {"vx_mps", si.vx_mps},
          {"vz_mps", si.vz_mps},   {"omega_radps", si.omega_radps}, {"depth_over_radius", s.depth()}};
}
}  // namespace

nlohmann::json impact_summary(const ImpactSpec& spec, const ImpactResult& r) {
  const double g = spec.gravity_mps2, R = spec.projectile.radius_m;
  const double ts = time_scale(g, R);
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : r.events) {
    nlohmann::json j = state_json(e.t_scaled, e.state, g, R);
    j["name"] = e.name;
    events.push_back(j);
  }
  const double speed = speed_from_froude(spec.launch.froude, g, R);
  nlohmann::json out = {
      {"outcome", to_string(r.outcome)},
      {"reason", r.reason},
      {"inputs",
       {{"gravity_mps2", g},
        {"gravity_name", gravity_name(g)},
        {"froude", spec.launch.froude},
        {"speed_mps", speed},
        {"angle_deg", rad_to_deg(spec.launch.angle_rad)},
        {"radius_m", R},
        {"height_over_radius", spec.launch.height_over_radius}}},
      {"max_depth_m", r.max_depth_over_radius * R},
      {"max_depth_over_radius", r.max_depth_over_radius},
      {"max_depth_time_s", r.t_max_depth_scaled * ts},
      {"max_depth_time_scaled", r.t_max_depth_scaled},
      {"first_contact_time_s", r.first_contact_time_scaled >= 0 ? r.first_contact_time_scaled * ts : -1.0},
      {"first_contact_time_scaled", r.first_contact_time_scaled},
      {"end_time_s", r.end_time_scaled * ts},
      {"end_time_scaled", r.end_time_scaled},
      {"time_scale_s", ts},
      {"events", events},
      {"final_state", state_json(r.end_time_scaled, r.final_state, g, R)},
      {"solver_stats",
       {{"steps", r.stats.steps},
        {"rhs_evaluations", r.stats.rhs_evals},
        {"root_evaluations", r.stats.root_evals},
        {"jacobian_evaluations", r.stats.jac_evals},
        {"reinitialisations", r.stats.reinits},
        {"error_test_failures", r.stats.error_test_fails},
        {"nonlinear_failures", r.stats.nonlinear_fails},
        {"wall_seconds", r.stats.wall_seconds}}},
      {"projectile_mass", projectile_mass_json(spec.projectile, spec.medium)},
      {"medium_file", medium_file_json(spec.medium)},
      {"config", impact_spec_to_json(spec)},
      {"metadata", run_metadata()},
  };
  return out;
}

void write_trajectory_csv(std::ostream& out, const ImpactSpec& spec, const ImpactResult& r) {
  const double g = spec.gravity_mps2, R = spec.projectile.radius_m;
  out << kTrajectoryHeader << '\n';
  char line[512];
  for (const auto& p : r.trajectory) {
    const SiState si = to_si(p.t_scaled, p.state, g, R);
    const double fr = std::hypot(p.state.vx, p.state.vz);
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
                  si.t_s, si.x_m, si.z_m, si.phi_rad, si.vx_mps, si.vz_mps, si.omega_radps, p.t_scaled,
                  p.state.x, p.state.z, fr);
    out << line;
  }
}

void write_impact_outputs(const std::string& dir, const ImpactSpec& spec, const ImpactResult& r) {
  ensure_directory(dir);
  {
    AtomicFile f(dir + "/trajectory.csv");
    write_trajectory_csv(f.stream(), spec, r);
    f.commit();
  }
  write_file_atomic(dir + "/summary.json", impact_summary(spec, r).dump(2) + "\n");
}

}  // namespace drft
