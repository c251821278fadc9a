// A `drft dem map` campaign as LAMMPS decks, and the LAMMPS runs judged back into a DEM map
// (docs/dem.md, "LAMMPS bridge"):
//
//   DIR/lammps_map.json            the campaign: the map config (overrides applied) and its directory
//   DIR/beds/<gravity>.lammps.data one data file per gravity, shared by that gravity's decks
//   DIR/cases/<gravity>/<case>/    one deck per case (in.lammps, lammps_export.json), as `dem map` names
//                                  its cases; after the LAMMPS run also projectile.dump and log.lammps
//   DIR/run_all.sh                 runs every deck under DIR with mpirun on $NP ranks
//
// `drft dem classify-lammps DIR` then writes, through the campaign engine of `dem map`, the outputs
// `dem map` would: map.csv, map.json, map.png, collapse.png, cases/<case>/summary.json.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_runner.hpp"
#include "drft/dem/dem_map.hpp"
#include "drft/dem/lammps_deck.hpp"

namespace drft::dem {

inline constexpr const char* kLammpsMapFormat = "drft-lammps-map 1";

// Writes every case of the map (all gravities and positions) as a deck under `dir` on the beds of
// `beds`; `config` (the map config with overrides applied) and `config_dir` are recorded so that
// classify-lammps can rebuild the map. ConfigError naming the key when an option has no LAMMPS
// equivalent (freeze, ...). Returns DIR/lammps_map.json.
nlohmann::json export_map_decks(const DemMapSpec& spec, const nlohmann::json& config, const std::string& config_dir,
                                const GravityBeds& beds, const LammpsExportOptions& options, const std::string& dir);

// Whether DIR holds an exported map (DIR/lammps_map.json).
bool is_lammps_map_export(const std::string& dir);
// DIR/lammps_map.json; ConfigError naming the file when missing or foreign.
nlohmann::json read_lammps_map_export(const std::string& dir);

// Evaluators that judge each case's LAMMPS run (deck_root/cases/<case>/) by drft's outcome rules and
// write out_cases_dir/<case>/summary.json and trajectory.csv. A case whose run is missing or
// malformed fails alone (ConfigError naming the file), as a failed case of `dem map` does.
EvaluatorFactory lammps_map_evaluator_factory(const DemMapSpec& spec, const std::string& deck_root,
                                              const std::string& out_cases_dir);

}  // namespace drft::dem
