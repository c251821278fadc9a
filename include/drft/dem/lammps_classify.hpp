// Judging a LAMMPS run of an exported impact deck (lammps_deck.hpp) by drft's own outcome
// rules: the projectile dump is turned into drft states (z = -y, t from the nominal launch)
// and fed to the same ImpactClassifier `drft dem impact` uses (D17), giving an ImpactResult
// that the usual writers turn into summary.json and trajectory.csv.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/dem/impact.hpp"
#include "drft/dem/impact_outcome.hpp"

namespace drft::dem {

// The manifest of an exported deck (DIR/lammps_export.json); ConfigError when missing or foreign.
nlohmann::json read_lammps_manifest(const std::string& dir);

// The projectile's states from a LAMMPS dump with columns id x y vx vy omegaz c_contacts, in the
// drft frame: t = step dt - advance, z = -y, v_z = -v_y, omega = -omega_z; phi integrated from
// omega (trapezoids from phi0). ConfigError naming the file and line on a malformed dump.
std::vector<ProjectileState> read_lammps_projectile_dump(const std::string& path, const nlohmann::json& manifest);

// Cost of a LAMMPS run from its log: "Loop time of T on P procs for S steps with N atoms".
struct LammpsRunCost {
  double loop_seconds = 0.0;
  int ranks = 0;
  std::int64_t steps = 0;
  std::string version;  // "LAMMPS (29 Sep 2021 - Update 2)"
};
LammpsRunCost read_lammps_log(const std::string& path);  // zeros when absent

// The `engine` object of a summary judged from a LAMMPS run: version, ranks, loop time, pair_coeff,
// wall model and what the export did not map.
nlohmann::json lammps_engine_json(const nlohmann::json& manifest, const LammpsRunCost& cost);

// The classifier fed with the states in order until it decides. When the dump ends first the
// result is unresolved with reason "run_end" (the LAMMPS run was shorter than the outcome).
ImpactResult classify_lammps_states(const nlohmann::json& manifest, const std::vector<ProjectileState>& states);

// A run deck directory judged as drft would: the result (wall and CPU seconds from log.lammps) and the
// summary.json of `dem impact` with `command` and an `engine` object (LAMMPS version, ranks, loop time,
// pair_coeff, wall model, what was not mapped) and the export's config.
struct LammpsCaseResult {
  ImpactResult result;
  nlohmann::json summary;
};
LammpsCaseResult classify_lammps_deck(const std::string& deck_dir, const std::string& command);

// out_dir/summary.json and out_dir/trajectory.csv of a classified deck (out_dir created).
void write_lammps_case(const LammpsCaseResult& c, const std::string& out_dir);

}  // namespace drft::dem
