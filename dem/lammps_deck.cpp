#include "drft/dem/lammps_deck.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/impact.hpp"

namespace drft::dem {

namespace {

namespace fs = std::filesystem;
using N = std::string (*)(double);
const N num = &lammps_number;

// Options of an impact job that LAMMPS cannot reproduce: a ConfigError naming the first one.
void check_mappable(const ImpactJob& job, const Bed& bed) {
  if (job.impact.freeze.enabled) {
    throw ConfigError("freeze", "freeze: frozen grains have no LAMMPS equivalent (LAMMPS integrates every grain); "
                                "export with --set freeze.enabled=false");
  }
  if (job.gravity_mps2 && *job.gravity_mps2 != bed.gravity_mps2) {
    throw ConfigError("gravity", "gravity = " + num(*job.gravity_mps2) + " m/s^2 differs from the bed's " +
                                     num(bed.gravity_mps2) +
                                     " m/s^2: the re-gravitation relax is not exported; re-gravitate the bed with "
                                     "`drft dem bed` (key regravitate) and export the relaxed bed");
  }
  if (!bed.walls.has_floor) throw ConfigError("bed", "bed: a bed without a floor cannot be exported");
}

LammpsBox box_for_launch(const Bed& bed, const LaunchState& launch) {
  const double rmax = bed.grains.max_radius(), R = launch.disc.radius_m;
  double top = -launch.disc.z_m + R;
  for (std::size_t i = 0; i < bed.grains.size(); ++i) top = std::max(top, -bed.grains.z_m[i] + bed.grains.radius_m[i]);
  const double xlo = bed.walls.has_sides ? bed.walls.left_x_m : launch.disc.x_m - R;
  const double xhi = bed.walls.has_sides ? bed.walls.right_x_m : launch.disc.x_m + R;
  double lo = xlo, hi = xhi;
  for (std::size_t i = 0; i < bed.grains.size(); ++i) {
    lo = std::min(lo, bed.grains.x_m[i] - bed.grains.radius_m[i]);
    hi = std::max(hi, bed.grains.x_m[i] + bed.grains.radius_m[i]);
  }
  const double margin = 2.0 * rmax;
  return {lo - margin, hi + margin, -bed.walls.floor_z_m - margin, top + 4.0 * R};
}

std::int64_t steps_for(double time_s, double dt_s) {
  return static_cast<std::int64_t>(std::ceil(time_s / dt_s - 1e-9));
}

struct DeckInputs {
  const ImpactJob& job;
  std::string data_file;  // as read_data names it
  const Bed& bed;
  const LaunchState& launch;
  TimeStepChoice ts;
  LammpsBox box;
  std::int64_t run_steps;
  std::int64_t frame_every_steps;  // 0: no frames
  LammpsRelease release;
};

void script_header(std::ostream& o, const DeckInputs& d) {
  write_lammps_script_header(o, d.bed, d.ts.dt_s, d.data_file, d.release, "dem export-lammps");
}

void script_forces(std::ostream& o, const DeckInputs& d) {
  write_lammps_script_forces(o, d.job.contact, d.bed, d.release, "all");
}

void script_projectile(std::ostream& o, const DeckInputs& d) {
  const DiscBody& b = d.launch.disc;
  const std::size_t id = d.bed.grains.size() + 1;
  o << "# projectile at drft's launch state, " << num(d.launch.advance_s)
    << " s before the nominal launch (t = 0)\n"
    << "create_atoms 2 single " << num(b.x_m) << " " << num(-b.z_m) << " 0 units box\n"
    << "set atom " << id << " diameter " << num(2.0 * b.radius_m) << " density "
    << num(lammps_sphere_density(b.mass_kg, b.radius_m)) << " omega 0 0 " << num(-b.omega_radps) << "\n"
    << "group grains type 1\ngroup projectile type 2\n"
    << "velocity projectile set " << num(b.vx_mps) << " " << num(-b.vz_mps) << " 0 units box\n"
    << "fix move_grains grains nve/sphere"
    << nve_sphere_inertia_option(d.bed.inertia_factor, "bed inertia_factor") << "\n"
    << "fix move_projectile projectile nve/sphere"
    << nve_sphere_inertia_option(d.job.impact.projectile.inertia_factor, "projectile.inertia_factor") << "\n"
    << "fix planar all enforce2d\n";
}

void script_output(std::ostream& o, const DeckInputs& d) {
  const int every = std::max(1, d.job.impact.sample_every_steps);
  o << "compute contacts all contact/atom\n"
    << "dump projectile projectile custom " << every << " projectile.dump id x y vx vy omegaz c_contacts\n"
    << "dump_modify projectile format float %.17g\n";
  if (d.frame_every_steps > 0) {
    o << "dump frames all custom " << d.frame_every_steps
      << " frames/frame_*.dump id type x y radius vx vy omegaz\n";
  }
  o << "thermo " << std::max<std::int64_t>(1000, d.run_steps / 100) << "\n"
    << "run " << d.run_steps << "\n";
}

nlohmann::json manifest(const DeckInputs& d, const ContactLaw& law) {
  const ImpactJob& job = d.job;
  const Bed& bed = d.bed;
  const ImpactSpec& spec = job.impact;
  const DiscBody& b = d.launch.disc;
  const ClassifierGeometry geo = classifier_geometry(bed, spec);
  const double R = spec.projectile.radius_m;
  nlohmann::json limits = {{"left_limit_m", nullptr}, {"right_limit_m", nullptr}};
  if (geo.left_limit_m) limits["left_limit_m"] = *geo.left_limit_m;
  if (geo.right_limit_m) limits["right_limit_m"] = *geo.right_limit_m;
  nlohmann::json m = {
      {"format", kLammpsExportFormat},
      {"command", "dem impact"},
      {"lammps_release", to_string(d.release)},
      {"pair_coeff", lammps_pair_model(job.contact, d.release)},
      {"wall_model", lammps_wall_model(job.contact, d.release)},
      {"grains", bed.grains.size()},
      {"projectile_id", bed.grains.size() + 1},
      {"dt_s", d.ts.dt_s},
      {"sample_every_steps", std::max(1, spec.sample_every_steps)},
      {"run_steps", d.run_steps},
      {"launch",
       {{"speed_mps", d.launch.speed_mps},
        {"froude", froude(d.launch.speed_mps, bed.gravity_mps2, R)},
        {"angle_rad", spec.launch.angle_rad},
        {"nominal_x_m", d.launch.nominal_x_m},
        {"advance_s", d.launch.advance_s},
        {"phi0_rad", b.phi_rad}}},
      {"projectile",
       {{"radius_m", R},
        {"simulated_mass_kg", b.mass_kg},
        {"mass_thickness_m", per_metre_thickness(bed.mass_model, bed.thickness_m)},
        {"mass_per_length_kgpm", b.mass_kg / per_metre_thickness(bed.mass_model, bed.thickness_m)},
        {"mass_convention", mass_convention(bed.mass_model)}}},
      {"time_step", {{"collision_duration_s", d.ts.collision_duration_s}, {"warning", d.ts.warning}}},
      {"classifier",
       {{"gravity_mps2", geo.gravity_mps2}, {"radius_m", geo.radius_m}, {"surface_z_m", geo.surface_z_m}}},
      {"outcome", to_json(spec.outcome)},
      {"config", job.resolved},
      {"not_mapped",
       {"the bed's contact history (" + std::to_string(bed.contacts.pairs.size()) + " pair and " +
            std::to_string(bed.contacts.walls.size()) + " wall springs): LAMMPS starts with empty springs",
        "the projectile's orientation: LAMMPS does not integrate it; phi is integrated from omega"}}};
  m["classifier"].update(limits);
  (void)law;
  return m;
}

}  // namespace

void write_lammps_data(const std::string& path, const Bed& bed, const LammpsBox& box) {
  const Particles& p = bed.grains;
  std::ostringstream o;
  o << "LAMMPS data file of a drft bed (" << p.size() << " grains, mass convention " << to_string(bed.mass_model)
    << "; z = -y)\n\n"
    << p.size() << " atoms\n2 atom types\n"
    << num(box.xlo) << " " << num(box.xhi) << " xlo xhi\n"
    << num(box.ylo) << " " << num(box.yhi) << " ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    o << i + 1 << " 1 " << num(2.0 * p.radius_m[i]) << " " << num(lammps_sphere_density(p.mass_kg[i], p.radius_m[i]))
      << " " << num(p.x_m[i]) << " " << num(-p.z_m[i]) << " 0\n";
  }
  o << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    o << i + 1 << " " << num(p.vx_mps[i]) << " " << num(-p.vz_mps[i]) << " 0 0 0 " << num(-p.omega_radps[i]) << "\n";
  }
  write_file_atomic(path, o.str());
}

nlohmann::json export_impact_deck(const ImpactJob& job, const Bed& bed, const LammpsExportOptions& options,
                                  const std::string& dir) {
  const ContactLaw law = make_contact_law(job.contact);
  check_mappable(job, bed);
  check_impact_preconditions(bed, law, job.impact);
  const LaunchState launch = launch_state(bed, job.impact);
  const TimeStepChoice ts = impact_time_step(bed, law, job.impact);
  const double R = job.impact.projectile.radius_m;
  const double duration = options.duration_s > 0.0
                              ? options.duration_s
                              : job.impact.outcome.t_max_scaled * time_scale(bed.gravity_mps2, R);
  const std::int64_t frames =
      job.output.frame_every_s > 0.0 && job.output.frames != FrameFormat::None
          ? std::max<std::int64_t>(1, std::llround(job.output.frame_every_s / ts.dt_s))
          : 0;
  const std::string data_file = options.data_file.empty() ? "bed.data" : options.data_file;
  const DeckInputs d{job, data_file, bed, launch, ts, box_for_launch(bed, launch),
                     steps_for(duration + launch.advance_s, ts.dt_s), frames, options.release};
  std::ostringstream script;
  script_header(script, d);
  script_forces(script, d);
  script_projectile(script, d);
  script_output(script, d);
  fs::create_directories(dir);
  if (frames > 0) fs::create_directories(fs::path(dir) / "frames");
  nlohmann::json m = manifest(d, law);
  m["duration_s"] = duration;
  m["data_file"] = data_file;
  if (options.data_file.empty()) write_lammps_data(dir + "/bed.data", bed, d.box);
  write_file_atomic(dir + "/in.lammps", script.str());
  write_file_atomic(dir + "/lammps_export.json", m.dump(2) + "\n");
  make_run_all_executable(dir + "/run_all.sh");
  return m;
}

void write_lammps_script_header(std::ostream& o, const Bed& bed, double dt_s, const std::string& data_file,
                                LammpsRelease release, const std::string& command) {
  o << "# LAMMPS deck written by `drft " << command << "` (docs/dem.md, \"LAMMPS bridge\").\n"
    << "# Contact law convention of LAMMPS " << to_string(release) << "; drft frame z (depth) = -y.\n"
    << "# Masses follow the bed's mass convention (" << to_string(bed.mass_model)
    << "): each atom's density is m / (4/3 pi r^3).\n"
    << "units si\ndimension 2\nboundary f fm p\natom_style sphere\natom_modify map array\n"
    << "comm_modify vel yes\nnewton off\nread_data " << data_file << "\n"
    << "timestep " << num(dt_s) << "\n"
    << "neighbor " << num(0.3 * bed.grains.mean_radius()) << " multi\n"
    << "neigh_modify delay 0 every 1 check yes\n";
}

void write_lammps_script_forces(std::ostream& o, const ContactParams& p, const Bed& bed, LammpsRelease release,
                                const std::string& gravity_group) {
  const std::string wall = lammps_wall_model(p, release);
  o << "pair_style granular\npair_coeff * * " << lammps_pair_model(p, release) << "\n"
    << "fix floor all wall/gran granular " << wall << " yplane " << num(-bed.walls.floor_z_m) << " NULL\n";
  if (bed.walls.has_sides) {
    o << "fix sides all wall/gran granular " << wall << " xplane " << num(bed.walls.left_x_m) << " "
      << num(bed.walls.right_x_m) << "\n";
  }
  o << "fix gravity " << gravity_group << " gravity " << num(bed.gravity_mps2) << " vector 0 -1 0\n";
}

void make_run_all_executable(const std::string& path) {
  write_file_atomic(path, lammps_run_all_script());
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
}

LammpsBox lammps_box(const Bed& bed, const ImpactSpec& impact) { return box_for_launch(bed, launch_state(bed, impact)); }

LammpsBox box_union(const LammpsBox& a, const LammpsBox& b) {
  return {std::min(a.xlo, b.xlo), std::max(a.xhi, b.xhi), std::min(a.ylo, b.ylo), std::max(a.yhi, b.yhi)};
}

std::string lammps_run_all_script() {
  return R"SH(#!/usr/bin/env bash
# Runs every LAMMPS deck (in.lammps) in this directory and its subdirectories, one after the
# other, each under mpirun on $NP ranks (default 1); LMP names the LAMMPS binary (default lmp).
# Then: drft dem classify-lammps DIR (for each case directory).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
np="${NP:-1}"
lmp="${LMP:-lmp}"
mpi=(mpirun -np "$np" --bind-to none)
if [ "$(id -u)" -eq 0 ]; then mpi+=(--allow-run-as-root); fi
if [ "$np" -gt "$(nproc)" ]; then mpi+=(--oversubscribe); fi
find "$here" -name in.lammps -print0 | sort -z | while IFS= read -r -d '' deck; do
  dir="$(dirname "$deck")"
  echo "run_all: $dir ($np ranks)"
  # stdin from /dev/null: mpirun would otherwise read the rest of the deck list
  (cd "$dir" && "${mpi[@]}" "$lmp" -in in.lammps -log log.lammps -screen none < /dev/null)
done
)SH";
}

}  // namespace drft::dem
