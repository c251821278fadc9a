#include "drft/campaign/map_row.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>

#include "drft/common/units.hpp"

namespace drft {

std::string to_string(RowStatus s) {
  switch (s) {
    case RowStatus::Ok: return "ok";
    case RowStatus::Inferred: return "inferred";
    case RowStatus::Unresolved: return "unresolved";
    case RowStatus::Failed: return "failed";
  }
  return "failed";
}

CellCode cell_code(const MapRow& row) {
  if (row.status == RowStatus::Failed) return CellCode::Failed;
  switch (row.outcome) {
    case Outcome::Ricochet: return CellCode::Ricochet;
    case Outcome::RollOut: return CellCode::RollOut;
    case Outcome::FullStop: return CellCode::FullStop;
    case Outcome::Unresolved: return CellCode::Unresolved;
  }
  return CellCode::Unresolved;
}

std::string cell_code_name(CellCode c) {
  switch (c) {
    case CellCode::Ricochet: return "ricochet";
    case CellCode::RollOut: return "roll_out";
    case CellCode::FullStop: return "full_stop";
    case CellCode::Unresolved: return "unresolved";
    case CellCode::Failed: return "failed";
    case CellCode::Mixed: return "mixed";
    case CellCode::Unknown: return "unknown";
  }
  return "unknown";
}

CellCode combine_repeats(const CellCode* codes, std::size_t n) {
  if (n == 0) return CellCode::Unknown;
  bool same = true, failed = false, unresolved = false;
  for (std::size_t k = 0; k < n; ++k) {
    same = same && codes[k] == codes[0];
    failed = failed || codes[k] == CellCode::Failed || codes[k] == CellCode::Unknown;
    unresolved = unresolved || codes[k] == CellCode::Unresolved;
  }
  if (same) return codes[0];
  if (failed) return CellCode::Failed;
  return unresolved ? CellCode::Unresolved : CellCode::Mixed;
}

Outcome outcome_of(CellCode c) {
  switch (c) {
    case CellCode::Ricochet: return Outcome::Ricochet;
    case CellCode::RollOut: return Outcome::RollOut;
    case CellCode::FullStop: return Outcome::FullStop;
    default: return Outcome::Unresolved;
  }
}

MapRow failed_row(const std::string& reason) {
  MapRow row;
  row.outcome = Outcome::Unresolved;
  row.status = RowStatus::Failed;
  row.reason = reason.empty() ? "unknown error" : reason;
  return row;
}

MapRow inferred_row(Outcome outcome) {
  MapRow row;
  row.outcome = outcome;
  row.status = RowStatus::Inferred;
  return row;
}

const char* map_csv_header() {
  return "gravity_mps2,froude,angle_deg,speed_mps,outcome,max_depth_over_radius,end_time_scaled,steps,status";
}

const char* map_csv_tail_header() { return "exit_froude,exit_angle_deg,final_depth_over_radius,travel_over_radius"; }

namespace {
std::string clean_reason(const std::string& reason) {
  std::string s = reason;
  for (char& ch : s) {
    if (ch == ',' || ch == ';') ch = ';';
    else if (ch == '"') ch = '\'';
    else if (ch == '|') ch = '/';
    else if (ch == '\n' || ch == '\r' || ch == '\t') ch = ' ';
  }
  return s;
}

void put_number(std::ostream& out, const char* fmt, double v) {
  if (!std::isfinite(v)) return;  // empty field
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  out << buf;
}
}  // namespace

std::string status_field(const MapRow& row) {
  if (row.status == RowStatus::Ok || row.status == RowStatus::Inferred) return to_string(row.status);
  return to_string(row.status) + ": " + clean_reason(row.reason);
}

void write_csv_row(std::ostream& out, const MapCase& c, double radius_m, const MapRow& row) {
  write_csv_fields(out, c, radius_m, row);
  out << ',';
  write_csv_tail(out, row);
}

void write_csv_tail(std::ostream& out, const MapRow& row) {
  put_number(out, "%.8g", row.exit_froude);
  out << ',';
  put_number(out, "%.8g", row.exit_angle_deg);
  out << ',';
  put_number(out, "%.8g", row.final_depth_over_radius);
  out << ',';
  put_number(out, "%.8g", row.travel_over_radius);
  out << '\n';
}

void write_csv_fields(std::ostream& out, const MapCase& c, double radius_m, const MapRow& row) {
  put_number(out, "%.10g", c.gravity_mps2);
  out << ',';
  put_number(out, "%.10g", c.froude);
  out << ',';
  put_number(out, "%.10g", c.angle_deg);
  out << ',';
  put_number(out, "%.10g", speed_from_froude(c.froude, c.gravity_mps2, radius_m));
  out << ',' << to_string(row.outcome) << ',';
  put_number(out, "%.8g", row.max_depth_over_radius);
  out << ',';
  put_number(out, "%.8g", row.end_time_scaled);
  out << ',';
  if (row.steps >= 0) out << row.steps;
  out << ',' << status_field(row);
}

std::string checkpoint_line(CellIndex cell, const MapRow& row) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "%llu %d %d %ld %.17g %.17g %.6g %.17g %.17g %.17g %.17g ",
                static_cast<unsigned long long>(cell), static_cast<int>(row.outcome), static_cast<int>(row.status),
                row.steps, row.max_depth_over_radius, row.end_time_scaled, row.wall_seconds, row.exit_froude,
                row.exit_angle_deg, row.final_depth_over_radius, row.travel_over_radius);
  std::string reason = clean_reason(row.reason);
  return std::string(buf) + "|" + reason + "|\n";
}

bool parse_checkpoint_line(const std::string& line, CellIndex& cell, MapRow& row) {
  if (line.size() < 2 || line.back() != '|') return false;  // the caller strips the '\n'
  unsigned long long c = 0;
  int outcome = 0, status = 0, consumed = 0;
  long steps = 0;
  char depth[48], end[48], wall[48], extra[4][48];
  if (std::sscanf(line.c_str(), "%llu %d %d %ld %47s %47s %47s %n", &c, &outcome, &status, &steps, depth, end, wall,
                  &consumed) != 7) {
    return false;
  }
  // The current format has four more numbers before the reason; the earlier one goes straight to it.
  int more = 0;
  const bool has_extra = line[static_cast<std::size_t>(consumed)] != '|' &&
                         std::sscanf(line.c_str() + consumed, "%47s %47s %47s %47s %n", extra[0], extra[1], extra[2],
                                     extra[3], &more) == 4;
  if (has_extra) consumed += more;
  if (outcome < 0 || outcome > 3 || status < 0 || status > 3) return false;
  const auto open = static_cast<std::size_t>(consumed);
  if (open >= line.size() || line[open] != '|' || line.find('|', open + 1) != line.size() - 1) return false;
  cell = c;
  row = MapRow{};
  row.outcome = static_cast<Outcome>(outcome);
  row.status = static_cast<RowStatus>(status);
  row.steps = steps;
  row.max_depth_over_radius = std::strtod(depth, nullptr);
  row.end_time_scaled = std::strtod(end, nullptr);
  row.wall_seconds = std::strtod(wall, nullptr);
  if (has_extra) {
    row.exit_froude = std::strtod(extra[0], nullptr);
    row.exit_angle_deg = std::strtod(extra[1], nullptr);
    row.final_depth_over_radius = std::strtod(extra[2], nullptr);
    row.travel_over_radius = std::strtod(extra[3], nullptr);
  }
  row.reason = line.substr(open + 1, line.size() - open - 2);
  return true;
}

}  // namespace drft
