// DEM output files, all written atomically (temporary name + rename):
//   trajectory.csv   projectile path, same columns as `drft run`
//   force_log.csv    intrusion force against depth
//   frames/frame_NNNNNN.dump  LAMMPS text dump (OVITO), y = -z (LAMMPS 2D frame, y up)
//   frames/frame_NNNNNN.vtk   legacy VTK POLYDATA points (ParaView), same frame
// Frame files carry grains (type 1) and disc bodies (type 2, id N+1...).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/dem/impact.hpp"
#include "drft/dem/intrusion.hpp"
#include "drft/dem/simulation.hpp"

namespace drft::dem {

// t_s,x_m,z_m,phi_rad,vx_mps,vz_mps,omega_radps,t_scaled,x_over_radius,z_over_radius,froude
// x is measured from the launch point, z is depth from the initial surface.
void write_trajectory_csv(const std::string& path, const ImpactResult& r);

// The results of an impact as summary.json keys (outcome, reason, inputs, depths, times, exit
// state for ricochets, time step, stats); callers add the config, metadata and their own keys.
nlohmann::json impact_result_json(const ImpactResult& r, std::size_t grains);

// The Froude-scaled path of a trajectory.csv (this format or `drft run`'s): t_scaled,
// x_over_radius, z_over_radius. Empty when the file is missing or lacks those columns.
struct ScaledPath {
  std::vector<double> t_scaled, x_over_radius, z_over_radius;
};
ScaledPath read_scaled_path(const std::string& trajectory_csv);

// t_s,x_m,z_m,depth_m,fx_npm,fz_npm,torque_nmpm,fx_per_length_npm2,fz_per_length_npm2,contacts
void write_force_log_csv(const std::string& path, const IntrusionResult& r, double length_m);
// summary.json of `dem intrude` for a result: body, samples, time step, stats, the force-slope fit
// over `fit_depth_m` when given, and the resolved config.
nlohmann::json intrusion_summary_json(const IntrusionResult& r, bool plate, double length_m, std::size_t grains,
                                      const std::optional<std::pair<double, double>>& fit_depth_m,
                                      const nlohmann::json& resolved);


struct FrameWriter {
  std::string dir;       // frames directory (created)
  bool dump = true;
  bool vtk = true;
  int written = 0;
  void write(const Simulation& sim);
};

}  // namespace drft::dem
