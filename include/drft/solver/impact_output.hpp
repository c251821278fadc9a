// Output files of one impact (README.md, One impact): summary.json and trajectory.csv.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/solver/impact.hpp"

namespace drft {

// Scaled state -> SI row values.
struct SiState {
  double t_s, x_m, z_m, phi_rad, vx_mps, vz_mps, omega_radps;
};
SiState to_si(double t_scaled, const ScaledState& s, double g_mps2, double radius_m);

// summary.json content: outcome, inputs, depths, times, events, final state, stats,
// resolved config and metadata.
nlohmann::json impact_summary(const ImpactSpec& spec, const ImpactResult& r);

// trajectory.csv: t_s,x_m,z_m,phi_rad,vx_mps,vz_mps,omega_radps,t_scaled,x_over_radius,z_over_radius,froude
inline constexpr const char* kTrajectoryHeader =
    "t_s,x_m,z_m,phi_rad,vx_mps,vz_mps,omega_radps,t_scaled,x_over_radius,z_over_radius,froude";
void write_trajectory_csv(std::ostream& out, const ImpactSpec& spec, const ImpactResult& r);

// Write both files atomically into `dir` (created if needed).
void write_impact_outputs(const std::string& dir, const ImpactSpec& spec, const ImpactResult& r);

}  // namespace drft
