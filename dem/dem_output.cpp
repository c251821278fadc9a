#include "drft/dem/dem_output.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "drft/common/atomic_file.hpp"
#include "drft/common/units.hpp"

namespace drft::dem {

namespace {

// Appends printf-formatted text to a string (fast enough for 1e4-grain frames).
template <class... A>
void put(std::string& s, const char* fmt, A... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  if (n > 0) s.append(buf, static_cast<std::size_t>(std::min(n, static_cast<int>(sizeof buf) - 1)));
}

// Appends v as printf("%.<precision>g") would, without the format parsing
// (std::to_chars general format is specified as that printf conversion).
void put_g(std::string& s, double v, int precision) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  s.append(buf, r.ptr);
}
template <class I>
void put_i(std::string& s, I v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

struct FrameAtom {
  long id;
  int type;
  double x, y, r, vx, vy, w;
};

std::vector<FrameAtom> frame_atoms(const Simulation& sim) {
  const Particles& p = sim.grains();
  std::vector<FrameAtom> a;
  a.reserve(p.size() + 1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    a.push_back({static_cast<long>(i) + 1, 1, p.x_m[i], -p.z_m[i], p.radius_m[i], p.vx_mps[i], -p.vz_mps[i],
                 -p.omega_radps[i]});
  }
  return a;
}

}  // namespace

void write_trajectory_csv(const std::string& path, const ImpactResult& r) {
  std::string s = "t_s,x_m,z_m,phi_rad,vx_mps,vz_mps,omega_radps,t_scaled,x_over_radius,z_over_radius,froude\n";
  const double R = r.radius_m, ts = time_scale(r.gravity_mps2, R), vs = velocity_scale(r.gravity_mps2, R);
  const double x0 = r.launch_x_m;  // x from the nominal launch point
  for (const auto& q : r.trajectory) {
    const double x = q.x_m - x0;
    put(s, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,", q.t_s, x, q.z_m, q.phi_rad, q.vx_mps, q.vz_mps, q.omega_radps);
    put(s, "%.9g,%.9g,%.9g,%.9g\n", q.t_s / ts, x / R, q.z_m / R, std::hypot(q.vx_mps, q.vz_mps) / vs);
  }
  write_file_atomic(path, s);
}

nlohmann::json impact_result_json(const ImpactResult& r, std::size_t grains) {
  const double R = r.radius_m, ts = time_scale(r.gravity_mps2, R), vs = velocity_scale(r.gravity_mps2, R);
  const double particle_steps = static_cast<double>(r.steps) * static_cast<double>(grains);
  nlohmann::json j;
  j["outcome"] = to_string(r.outcome);
  j["reason"] = r.reason;
  j["inputs"] = {{"froude", r.froude},
                 {"speed_mps", r.speed_mps},
                 {"angle_deg", rad_to_deg(r.angle_rad)},
                 {"gravity_mps2", r.gravity_mps2},
                 {"radius_m", R},
                 {"simulated_mass_kg", r.simulated_mass_kg},
                 {"mass_thickness_m", r.mass_thickness_m},
                 {"mass_per_length_kgpm", r.mass_per_length_kgpm},
                 {"mass_convention", r.mass_convention},
                 {"launch_x_m", r.launch_x_m},
                 {"launch_advance_s", r.launch_advance_s}};
  j["max_depth_m"] = r.max_depth_m;
  j["max_depth_over_radius"] = r.max_depth_m / R;
  j["final_depth_over_radius"] = r.final_depth_m / R;
  j["x_at_max_depth_m"] = r.x_at_max_depth_m;
  j["travel_after_max_depth_over_radius"] = (r.final_x_m - r.x_at_max_depth_m) / R;
  j["first_contact_time_s"] = r.first_contact_time_s;
  j["end_time_s"] = r.end_time_s;
  j["end_time_scaled"] = r.end_time_s / ts;
  if (r.outcome == Outcome::Ricochet) {
    j["exit"] = {{"speed_mps", r.exit_speed_mps}, {"froude", r.exit_speed_mps / vs}, {"angle_deg", r.exit_angle_deg}};
  }
  j["time_step"] = {{"dt_s", r.dt_s},
                    {"collision_duration_s", r.collision_duration_s},
                    {"steps_per_collision", r.collision_duration_s / r.dt_s}};
  if (!r.dt_warning.empty()) j["time_step"]["warning"] = r.dt_warning;
  j["stats"] = {{"steps", r.steps},
                {"grains", grains},
                {"wall_seconds", r.wall_seconds},
                {"cpu_seconds", r.cpu_seconds},
                {"particle_steps_per_s", r.wall_seconds > 0 ? particle_steps / r.wall_seconds : 0.0},
                {"integrated_particle_steps", r.integrated_grain_steps},
                {"integrated_particle_steps_per_s", r.wall_seconds > 0 ? r.integrated_grain_steps / r.wall_seconds : 0.0},
                {"particle_steps_per_cpu_s", r.cpu_seconds > 0 ? particle_steps / r.cpu_seconds : 0.0}};
  return j;
}

ScaledPath read_scaled_path(const std::string& file) {
  ScaledPath p;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return p;
  std::vector<std::string> cols;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  const auto col = [&](const char* name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  const std::size_t it = col("t_scaled"), ix = col("x_over_radius"), iz = col("z_over_radius");
  if (it >= cols.size() || ix >= cols.size() || iz >= cols.size()) return p;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) v.push_back(std::strtod(f.c_str(), nullptr));
    if (v.size() < cols.size()) continue;
    p.t_scaled.push_back(v[it]);
    p.x_over_radius.push_back(v[ix]);
    p.z_over_radius.push_back(v[iz]);
  }
  return p;
}

void write_force_log_csv(const std::string& path, const IntrusionResult& r, double length_m) {
  std::string s = "t_s,x_m,z_m,depth_m,fx_npm,fz_npm,torque_nmpm,fx_per_length_npm2,fz_per_length_npm2,contacts\n";
  for (const auto& q : r.samples) {
    put(s, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,", q.t_s, q.x_m, q.z_m, q.depth_m, q.fx_npm, q.fz_npm, q.torque_nmpm);
    put(s, "%.9g,%.9g,%.4g\n", q.fx_npm / length_m, q.fz_npm / length_m, q.contacts);
  }
  write_file_atomic(path, s);
}

nlohmann::json intrusion_summary_json(const IntrusionResult& r, bool plate, double length_m, std::size_t grains,
                                      const std::optional<std::pair<double, double>>& fit_depth_m,
                                      const nlohmann::json& resolved) {
  nlohmann::json j;
  j["body"] = plate ? "plate" : "disc";
  j["samples"] = r.samples.size();
  j["time_step"] = {{"dt_s", r.dt_s}, {"collision_duration_s", r.collision_duration_s}};
  j["stats"] = {{"steps", r.steps}, {"grains", grains}, {"wall_seconds", r.wall_seconds}};
  if (fit_depth_m) {
    const ForceSlope f = fit_force_slope(r, length_m, fit_depth_m->first, fit_depth_m->second);
    j["fit"] = {{"dfx_per_length_ddepth_npm3", f.dfx_per_length_ddepth},
                {"dfz_per_length_ddepth_npm3", f.dfz_per_length_ddepth},
                {"samples", f.samples}};
  }
  j["config"] = resolved;
  return j;
}

void FrameWriter::write(const Simulation& sim) {
  if (!dump && !vtk) return;
  if (written == 0) ensure_directory(dir);
  std::vector<FrameAtom> atoms = frame_atoms(sim);
  const Particles& p = sim.grains();
  for (int k = 0; k < sim.disc_count(); ++k) {
    const DiscBody& b = sim.disc(k);
    atoms.push_back({static_cast<long>(p.size()) + 1 + k, 2, b.x_m, -b.z_m, b.radius_m, b.vx_mps, -b.vz_mps,
                     -b.omega_radps});
  }
  char name[64];
  std::snprintf(name, sizeof name, "/frame_%06d", written);
  const BoxWalls& w = sim.walls();
  if (dump) {
    std::string s;
    s.reserve(atoms.size() * 90 + 256);
    put(s, "ITEM: TIMESTEP\n%lld\nITEM: TIME\n%.9g\nITEM: NUMBER OF ATOMS\n%zu\n",
        static_cast<long long>(sim.steps()), sim.time_s(), atoms.size());
    double ylo = -w.floor_z_m, yhi = ylo;
    for (const auto& a : atoms) yhi = std::max(yhi, a.y + a.r);
    put(s, "ITEM: BOX BOUNDS ff ff pp\n%.9g %.9g\n%.9g %.9g\n-0.5 0.5\n", w.left_x_m, w.right_x_m, ylo, yhi);
    s += "ITEM: ATOMS id type x y z radius vx vy vz omegaz\n";
    for (const auto& a : atoms) {  // "%ld %d %.7g %.7g 0 %.6g %.6g %.6g 0 %.6g\n"
      put_i(s, a.id); s += ' ';
      put_i(s, a.type); s += ' ';
      put_g(s, a.x, 7); s += ' ';
      put_g(s, a.y, 7); s += " 0 ";
      put_g(s, a.r, 6); s += ' ';
      put_g(s, a.vx, 6); s += ' ';
      put_g(s, a.vy, 6); s += " 0 ";
      put_g(s, a.w, 6); s += '\n';
    }
    write_file_atomic(dir + name + ".dump", s);
  }
  if (vtk) {
    std::string s;
    s.reserve(atoms.size() * 80 + 256);
    put(s, "# vtk DataFile Version 3.0\ndrft dem t = %.9g s\nASCII\nDATASET POLYDATA\nPOINTS %zu double\n",
        sim.time_s(), atoms.size());
    for (const auto& a : atoms) {
      put_g(s, a.x, 7); s += ' ';
      put_g(s, a.y, 7); s += " 0\n";
    }
    put(s, "VERTICES %zu %zu\n", atoms.size(), 2 * atoms.size());
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      s += "1 ";
      put_i(s, i); s += '\n';
    }
    put(s, "POINT_DATA %zu\nSCALARS radius double 1\nLOOKUP_TABLE default\n", atoms.size());
    for (const auto& a : atoms) {
      put_g(s, a.r, 6); s += '\n';
    }
    s += "SCALARS type int 1\nLOOKUP_TABLE default\n";
    for (const auto& a : atoms) {
      put_i(s, a.type); s += '\n';
    }
    s += "VECTORS velocity double\n";
    for (const auto& a : atoms) {
      put_g(s, a.vx, 6); s += ' ';
      put_g(s, a.vy, 6); s += " 0\n";
    }
    write_file_atomic(dir + name + ".vtk", s);
  }
  ++written;
}

}  // namespace drft::dem
