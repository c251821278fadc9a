// A `drft dem intrude` case with a driven disc written as a LAMMPS deck, and the LAMMPS run read
// back as drft's intrusion result (docs/dem.md, "LAMMPS bridge"):
//
//   DIR/bed.data, DIR/run_all.sh   as for an impact deck (lammps_deck.hpp)
//   DIR/in.lammps                  the disc is atom N + 1 (type 2), moved by `fix move linear` at the
//                                  drive velocity, excluded from gravity, and 1e12 times as heavy as
//                                  the heaviest grain, so that a contact's effective mass is the
//                                  grain's (drft's driven bodies are of infinite mass); `fix ave/time`
//                                  writes the grain force, torque, centre and contact count on it,
//                                  averaged over every sample_every_steps steps, to intruder.txt
//   DIR/lammps_export.json         manifest (command "dem intrude")
//
// Plates are not exported: drft's plate is a capsule body with its own contact geometry, which no
// LAMMPS atom or granular wall reproduces (ConfigError naming `body`).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "drft/dem/bed.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/dem/intrusion.hpp"
#include "drft/dem/lammps_deck.hpp"

namespace drft::dem {

// Checks the job (disc body, no spin, gravity of the bed, ...; ConfigError naming the key) and writes
// the deck into `dir`. Returns the manifest.
nlohmann::json export_intrude_deck(const IntrudeJob& job, const Bed& bed, const LammpsExportOptions& options,
                                   const std::string& dir);

// Whether a deck manifest is that of an intrusion.
bool is_intrude_manifest(const nlohmann::json& manifest);

// The samples of DIR/intruder.txt in drft's frame and units (forces per metre of thickness, z down):
// sample k is the average over steps (k - 1) n + 1 .. k n, stamped at its mean time, as drft's are
// (a final partial window, which drft keeps, is not written by fix ave/time). ConfigError naming the
// file and line when it is missing or malformed.
IntrusionResult read_lammps_intrusion(const std::string& dir, const nlohmann::json& manifest);

}  // namespace drft::dem
