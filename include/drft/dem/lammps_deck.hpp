// A `drft dem impact` case written as a LAMMPS deck (docs/dem.md, "LAMMPS bridge"):
//
//   DIR/bed.data            LAMMPS data file (atom_style sphere) of the bed: ids 1..N in drft's id
//                           order, diameters, per-atom densities that give drft's masses, velocities
//   DIR/in.lammps           input script: pair_style granular, fix wall/gran, gravity, fix nve/sphere,
//                           enforce2d, the projectile inserted at drft's launch state, drft's dt, and
//                           a dump of the projectile (projectile.dump) every sample_every_steps
//   DIR/lammps_export.json  everything `drft dem classify-lammps` needs to judge the run as drft would
//   DIR/run_all.sh          runs every deck under DIR with mpirun on $NP ranks (default 1)
//
// Frame: LAMMPS 2D has y up: y = -z, v_y = -v_z, omega_z = -omega. Grain i is atom i + 1 (type 1),
// the projectile is atom N + 1 (type 2).
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/dem/bed.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/dem/lammps_script.hpp"

namespace drft::dem {

inline constexpr const char* kLammpsExportFormat = "drft-lammps-export 2";

struct LammpsExportOptions {
  LammpsRelease release = LammpsRelease::Stable2021;
  double duration_s = 0.0;   // simulated time after the nominal launch; <= 0: outcome.t_max_scaled sqrt(R/g)
  // A data file shared by several decks (a map's decks of one gravity), as the deck's `read_data`
  // names it (relative to the deck's directory); the deck then writes no bed.data of its own, and the
  // shared file's box must contain this case's box (lammps_box). Empty: DIR/bed.data.
  std::string data_file;
};

// Box of the data file: the walls plus a margin, open (shrink-wrapped) above. [m, LAMMPS frame]
struct LammpsBox {
  double xlo, xhi, ylo, yhi;
};

// The box a deck of this impact needs: every grain and the projectile's start, with margins.
LammpsBox lammps_box(const Bed& bed, const ImpactSpec& impact);
// The smallest box holding both.
LammpsBox box_union(const LammpsBox& a, const LammpsBox& b);

// The data file of a bed (grains only); `box` must contain every grain.
void write_lammps_data(const std::string& path, const Bed& bed, const LammpsBox& box);

// Checks that every option of the job has a LAMMPS equivalent (ConfigError naming the first that
// does not), then writes the four files above into `dir` (created). Returns the manifest.
nlohmann::json export_impact_deck(const ImpactJob& job, const Bed& bed, const LammpsExportOptions& options,
                                  const std::string& dir);

// The run_all.sh that runs every in.lammps found in DIR and its subdirectories.
std::string lammps_run_all_script();
// Writes it to `path`, executable.
void make_run_all_executable(const std::string& path);

// The parts every deck shares: units, 2D, atom style, the data file, the time step and neighbour
// settings; then the pair style, the floor and side walls and gravity (on `gravity_group`).
void write_lammps_script_header(std::ostream& o, const Bed& bed, double dt_s, const std::string& data_file,
                                LammpsRelease release, const std::string& command);
void write_lammps_script_forces(std::ostream& o, const ContactParams& contact, const Bed& bed,
                                LammpsRelease release, const std::string& gravity_group);

}  // namespace drft::dem
