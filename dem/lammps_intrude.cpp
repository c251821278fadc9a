#include "drft/dem/lammps_intrude.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {

namespace {

namespace fs = std::filesystem;
using N = std::string (*)(double);
const N num = &lammps_number;

constexpr double kDrivenMassFactor = 1e12;  // intruder mass / heaviest grain: m_eff = grain's to 1e-12

void check_mappable(const IntrudeJob& job, const Bed& bed) {
  if (job.plate) {
    throw ConfigError("body", "body: plate intrusions have no LAMMPS equivalent (drft's plate is a capsule body "
                              "with its own contact geometry); a disc intrusion (body \"disc\") exports");
  }
  if (job.disc_spec.spin_radps != 0.0) {
    throw ConfigError("disc.spin_radps", "disc.spin_radps: a spinning driven disc is not exported (fix move linear "
                                         "does not drive the spin); export with disc.spin_radps = 0");
  }
  if (job.gravity_mps2 && *job.gravity_mps2 != bed.gravity_mps2) {
    throw ConfigError("gravity", "gravity = " + num(*job.gravity_mps2) + " m/s^2 differs from the bed's " +
                                     num(bed.gravity_mps2) + " m/s^2: re-gravitate the bed with `drft dem bed` first");
  }
  if (!bed.walls.has_floor) throw ConfigError("bed", "bed: a bed without a floor cannot be exported");
}

// The driven disc as run_disc_intrusion places and moves it.
struct Drive {
  double x0_m, z0_m, vx_mps, vz_mps;
  TimeStepChoice ts;
  std::int64_t steps;
};

Drive drive_of(const IntrudeJob& job, const Bed& bed, const ContactLaw& law) {
  const DiscIntrusionSpec& s = job.disc_spec;
  Drive d{};
  d.x0_m = s.x_m ? *s.x_m : 0.5 * (bed.walls.left_x_m + bed.walls.right_x_m);
  d.z0_m = bed.surface_z_m + (s.start_depth_m ? *s.start_depth_m : -s.radius_m);
  d.vx_mps = s.speed_mps * std::cos(s.gamma_rad);
  d.vz_mps = s.speed_mps * std::sin(s.gamma_rad);
  const double v = std::max(10.0 * s.speed_mps, 0.01);
  d.ts = choose_time_step(law, bed.grains, v, s.dt_s, s.steps_per_contact);
  enforce_time_step(d.ts, s.allow_coarse_dt);
  d.steps = static_cast<std::int64_t>(std::ceil(s.travel_m / (s.speed_mps * d.ts.dt_s)));
  return d;
}

LammpsBox intrude_box(const Bed& bed, const Drive& d, double R, double travel_s) {
  const Particles& p = bed.grains;
  const double x1 = d.x0_m + d.vx_mps * travel_s, z1 = d.z0_m + d.vz_mps * travel_s;
  double lo = std::min({bed.walls.left_x_m, d.x0_m - R, x1 - R}), hi = std::max({bed.walls.right_x_m, d.x0_m + R, x1 + R});
  double top = std::max(-d.z0_m, -z1) + R, bottom = -bed.walls.floor_z_m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    lo = std::min(lo, p.x_m[i] - p.radius_m[i]);
    hi = std::max(hi, p.x_m[i] + p.radius_m[i]);
    top = std::max(top, -p.z_m[i] + p.radius_m[i]);
  }
  bottom = std::min(bottom, std::min(-d.z0_m, -z1) - R);
  const double margin = 2.0 * p.max_radius();
  return {lo - margin, hi + margin, bottom - margin, top + 4.0 * R};
}

std::string intrude_script(const IntrudeJob& job, const Bed& bed, const Drive& d, LammpsRelease release) {
  const DiscIntrusionSpec& s = job.disc_spec;
  double heaviest = 0.0;
  for (double m : bed.grains.mass_kg) heaviest = std::max(heaviest, m);
  const std::size_t id = bed.grains.size() + 1;
  const int every = std::max(1, s.sample_every_steps);
  std::ostringstream o;
  write_lammps_script_header(o, bed, d.ts.dt_s, "bed.data", release, "dem export-lammps");
  o << "# the driven disc (drft: infinite mass, prescribed velocity): atom " << id << "\n"
    << "create_atoms 2 single " << num(d.x0_m) << " " << num(-d.z0_m) << " 0 units box\n"
    << "set atom " << id << " diameter " << num(2.0 * s.radius_m) << " density "
    << num(lammps_sphere_density(kDrivenMassFactor * heaviest, s.radius_m)) << " omega 0 0 0\n"
    << "group grains type 1\ngroup intruder type 2\n";
  write_lammps_script_forces(o, job.contact, bed, release, "grains");
  o << "fix move_grains grains nve/sphere" << nve_sphere_inertia_option(bed.inertia_factor, "bed inertia_factor") << "\n"
    << "fix drive intruder move linear " << num(d.vx_mps) << " " << num(-d.vz_mps) << " 0\n"
    << "fix planar all enforce2d\n"
    << "compute contacts all contact/atom\n"
    << "compute torque intruder property/atom tqz\n"
    << "compute force_on intruder reduce sum fx fy c_torque\n"
    << "compute centre intruder reduce sum x y\n"
    << "compute touching intruder reduce sum c_contacts\n"
    << "fix log intruder ave/time 1 " << every << " " << every
    << " c_force_on[1] c_force_on[2] c_force_on[3] c_centre[1] c_centre[2] c_touching file intruder.txt format "
       "\" %.17g\"\n"
    << "thermo " << std::max<std::int64_t>(1000, d.steps / 100) << "\n"
    << "run " << d.steps << "\n";
  return o.str();
}

[[noreturn]] void bad(const std::string& path, int line, const std::string& what) {
  throw ConfigError(path, path + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

}  // namespace

nlohmann::json export_intrude_deck(const IntrudeJob& job, const Bed& bed, const LammpsExportOptions& options,
                                   const std::string& dir) {
  check_mappable(job, bed);
  const ContactLaw law = make_contact_law(job.contact);
  const Drive d = drive_of(job, bed, law);
  const DiscIntrusionSpec& s = job.disc_spec;
  fs::create_directories(dir);
  write_lammps_data(dir + "/bed.data", bed, intrude_box(bed, d, s.radius_m, static_cast<double>(d.steps) * d.ts.dt_s));
  write_file_atomic(dir + "/in.lammps", intrude_script(job, bed, d, options.release));
  nlohmann::json fit = nullptr;
  if (job.fit_depth_m) fit = {job.fit_depth_m->first, job.fit_depth_m->second};
  const nlohmann::json m = {
      {"format", kLammpsExportFormat},
      {"command", "dem intrude"},
      {"lammps_release", to_string(options.release)},
      {"pair_coeff", lammps_pair_model(job.contact, options.release)},
      {"wall_model", lammps_wall_model(job.contact, options.release)},
      {"grains", bed.grains.size()},
      {"intruder_id", bed.grains.size() + 1},
      {"body", "disc"},
      {"radius_m", s.radius_m},
      {"dt_s", d.ts.dt_s},
      {"collision_duration_s", d.ts.collision_duration_s},
      {"dt_warning", d.ts.warning},
      {"sample_every_steps", std::max(1, s.sample_every_steps)},
      {"run_steps", d.steps},
      {"thickness_m", per_metre_thickness(bed.mass_model, bed.thickness_m)},
      {"surface_z_m", bed.surface_z_m},
      {"fit_depth_m", fit},
      {"config", job.resolved},
      {"not_mapped",
       {"the bed's contact history (" + std::to_string(bed.contacts.pairs.size()) + " pair and " +
            std::to_string(bed.contacts.walls.size()) + " wall springs): LAMMPS starts with empty springs",
        "the final partial averaging window: fix ave/time writes full windows only"}}};
  write_file_atomic(dir + "/lammps_export.json", m.dump(2) + "\n");
  make_run_all_executable(dir + "/run_all.sh");
  return m;
}

bool is_intrude_manifest(const nlohmann::json& m) { return m.value("command", "") == "dem intrude"; }

IntrusionResult read_lammps_intrusion(const std::string& dir, const nlohmann::json& m) {
  const std::string path = dir + "/intruder.txt";
  std::ifstream in(path);
  if (!in) bad(path, 0, "cannot open the intruder force log (has the deck been run? see run_all.sh)");
  const double dt = m.at("dt_s").get<double>(), t = m.at("thickness_m").get<double>();
  const double surface = m.at("surface_z_m").get<double>();
  const double n = m.at("sample_every_steps").get<double>();
  IntrusionResult r;
  r.dt_s = dt;
  r.collision_duration_s = m.at("collision_duration_s").get<double>();
  r.dt_warning = m.at("dt_warning").get<std::string>();
  std::string s;
  int line = 0;
  while (std::getline(in, s)) {
    ++line;
    if (s.empty() || s[0] == '#') continue;
    std::istringstream ls(s);
    double step = 0, fx = 0, fy = 0, tq = 0, x = 0, y = 0, c = 0;
    if (!(ls >> step >> fx >> fy >> tq >> x >> y >> c)) bad(path, line, "expected: step fx fy tqz x y contacts");
    const double z = -y;
    r.samples.push_back({dt * (step - 0.5 * (n - 1.0)), x, z, z - surface, fx / t, 0.0 - fy / t, 0.0 - tq / t, c});
    r.steps = static_cast<std::int64_t>(step);
  }
  if (r.samples.empty()) bad(path, 0, "no sample (the run was shorter than one averaging window)");
  return r;
}

}  // namespace drft::dem
