// One row of a behaviour map: what a case gave, how it is written to map.csv and
// to the resume checkpoint.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>

#include "drft/common/outcome.hpp"
#include "drft/campaign/map_grid.hpp"

namespace drft {

// ok: solved and classified; inferred: adaptive refinement filled it from equal corners;
// unresolved: T_max reached (a physical limit); failed: the solve threw or the integrator failed.
enum class RowStatus : std::uint8_t { Ok, Inferred, Unresolved, Failed };
std::string to_string(RowStatus s);  // "ok", "inferred", "unresolved", "failed"

struct MapRow {
  Outcome outcome = Outcome::Unresolved;
  RowStatus status = RowStatus::Failed;
  double max_depth_over_radius = std::numeric_limits<double>::quiet_NaN();
  double end_time_scaled = std::numeric_limits<double>::quiet_NaN();
  long steps = -1;       // integrator steps (-1: not solved)
  std::string reason;    // for unresolved / failed
  double wall_seconds = 0;  // time spent solving (not written to map.csv)
  // Ricochets: speed / sqrt(gR) and angle above the horizontal [deg] at the exit (NaN otherwise).
  double exit_froude = std::numeric_limits<double>::quiet_NaN();
  double exit_angle_deg = std::numeric_limits<double>::quiet_NaN();
  // At the end: depth of the lowest point / R, and centre travel since the deepest point / R.
  double final_depth_over_radius = std::numeric_limits<double>::quiet_NaN();
  double travel_over_radius = std::numeric_limits<double>::quiet_NaN();
};

// Compact per-cell outcome kept for every cell (statistics, pictures, refinement).
// Mixed: the repeats of a cell (a DEM map's impactor positions) disagree.
enum class CellCode : std::uint8_t {
  Ricochet = 0, RollOut = 1, FullStop = 2, Unresolved = 3, Failed = 4, Mixed = 5, Unknown = 255
};
inline constexpr int kCellCodeCount = 6;
CellCode cell_code(const MapRow& row);
// "ricochet", "roll_out", "full_stop", "unresolved", "failed", "mixed"
std::string cell_code_name(CellCode c);
// The code of a cell from its repeats: their common code, else failed if any failed, else
// unresolved if any is unresolved, else mixed.
CellCode combine_repeats(const CellCode* codes, std::size_t n);

// The row of a case whose evaluation threw.
MapRow failed_row(const std::string& reason);
// A cell that adaptive refinement filled from its corners.
MapRow inferred_row(Outcome outcome);
Outcome outcome_of(CellCode c);

// map.csv: gravity_mps2,froude,angle_deg,speed_mps,outcome,max_depth_over_radius,end_time_scaled,steps,status
// then (after any columns a map adds) exit_froude,exit_angle_deg,final_depth_over_radius,travel_over_radius.
const char* map_csv_header();
const char* map_csv_tail_header();
// The first nine fields, without a line end.
void write_csv_fields(std::ostream& out, const MapCase& c, double radius_m, const MapRow& row);
// The tail fields, with the line end.
void write_csv_tail(std::ostream& out, const MapRow& row);
// status column: "ok", "inferred", "unresolved: <reason>", "failed: <reason>" (commas, quotes and
// line breaks in the reason are replaced so the field never needs quoting).
std::string status_field(const MapRow& row);
void write_csv_row(std::ostream& out, const MapCase& c, double radius_m, const MapRow& row);

// Checkpoint line: exact (round-trip) values, one line per finished case, '\n'-terminated. Lines
// of the earlier format without the exit and end fields are still read.
std::string checkpoint_line(CellIndex cell, const MapRow& row);
// False for a malformed or truncated line.
bool parse_checkpoint_line(const std::string& line, CellIndex& cell, MapRow& row);

}  // namespace drft
