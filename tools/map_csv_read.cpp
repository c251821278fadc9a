#include "map_csv_read.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "drft/common/error.hpp"

namespace drft::cli {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    f.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return f;
}

// A number of map.csv, or NaN for an empty field (inferred cells).
double number(const std::string& field, const std::string& path, std::size_t line) {
  if (field.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (end == field.c_str() || *end != '\0') {
    throw ConfigError(path, path + ":" + std::to_string(line) + ": not a number: \"" + field + "\"");
  }
  return v;
}

}  // namespace

std::string read_map_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, path + ": cannot read (is this a map output directory?)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<CsvCase> read_map_csv(const std::string& path) {
  std::istringstream in(read_map_file(path));
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(path, path + ": empty file");
  const std::vector<std::string> head = split(line);
  auto column = [&](const char* name, bool required) -> long {
    for (std::size_t k = 0; k < head.size(); ++k) {
      if (head[k] == name) return static_cast<long>(k);
    }
    if (required) throw ConfigError(path, path + ": no column \"" + name + "\" (not a map.csv)");
    return -1;
  };
  const long cg = column("gravity_mps2", true), cf = column("froude", true), ca = column("angle_deg", true),
             co = column("outcome", true), cd = column("max_depth_over_radius", true),
             ce = column("end_time_scaled", true), cs = column("status", true), cp = column("position", false),
             cxf = column("exit_froude", false), cxa = column("exit_angle_deg", false);
  std::vector<CsvCase> rows;
  std::size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    if (f.size() != head.size()) {
      throw ConfigError(path, path + ":" + std::to_string(n) + ": " + std::to_string(f.size()) + " fields, expected " +
                                  std::to_string(head.size()));
    }
    CsvCase c;
    c.gravity = number(f[cg], path, n);
    c.froude = number(f[cf], path, n);
    c.angle = number(f[ca], path, n);
    c.position = cp >= 0 ? static_cast<std::size_t>(number(f[cp], path, n)) : 0;
    c.code = page_code(f[co], f[cs]);
    c.depth = number(f[cd], path, n);
    c.end = number(f[ce], path, n);
    c.exit_froude = cxf >= 0 ? number(f[cxf], path, n) : std::nan("");
    c.exit_angle = cxa >= 0 ? number(f[cxa], path, n) : std::nan("");
    rows.push_back(c);
  }
  return rows;
}


char page_code(const std::string& outcome, const std::string& status) {
  if (status.rfind("failed", 0) == 0) return '4';
  if (outcome == "ricochet") return '0';
  if (outcome == "roll_out") return '1';
  if (outcome == "full_stop") return '2';
  if (outcome == "unresolved") return '3';
  return '9';
}

}  // namespace drft::cli
