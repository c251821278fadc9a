// Bed files: the native text format written by `drft dem bed` and read by
// `drft dem impact|intrude`, and importers for beds made elsewhere.
//
// Native format (text, SI, docs/dem.md "Bed file format"):
//   drft-dem-bed 1
//   {one-line JSON header: gravity, surface, walls, mass model, density, info}
//   grains N
//   id x_m z_m vx_mps vz_mps omega_radps phi_rad radius_m      (N lines)
//   pairs M
//   i j xi_t_m xi_roll_m                                         (M lines)
//   walls K
//   i wall xi_t_m xi_roll_m                                      (K lines; wall 0 floor, 1 left, 2 right)
//
// Imports (LAMMPS 2D frame x, y with y UP; converted to z = -y, v_z = -v_y,
// omega = -omega_z): a LAMMPS text dump (last frame; `ITEM: ATOMS` with id, x, y
// and radius or diameter columns, as OVITO reads), a LAMMPS data file
// (atom_style sphere: id type diameter density x y z; optional Velocities), or
// a whitespace table `id x y radius` ('#' starts a comment). Imported beds have
// walls at the grain extents, no history, and are re-settled by `drft dem bed`.
#pragma once

#include <string>

#include "drft/dem/bed.hpp"

namespace drft::dem {

void save_bed(const Bed& bed, const std::string& path);  // atomic write
Bed load_bed(const std::string& path);                     // throws ConfigError naming the file and line

enum class ImportFormat { Auto, LammpsDump, LammpsData, Table };
ImportFormat parse_import_format(const std::string& s);  // "auto" | "lammps_dump" | "lammps_data" | "table"; ConfigError otherwise

struct ImportOptions {
  ImportFormat format = ImportFormat::Auto;
  MassModel mass_model = MassModel::Slab;
  double thickness_m = 0.0;        // slab thickness [m]; <= 0: the mean diameter of the imported grains
  double density_kgpm3 = 2500.0;   // overrides the data file's per-atom density
  double inertia_factor = 0.5;
  double gravity_mps2 = 9.81;
};

Bed import_bed(const std::string& path, const ImportOptions& options);

}  // namespace drft::dem
