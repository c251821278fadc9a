// map.csv of a map output directory (drft map or drft dem map) read back: one entry per case.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace drft::cli {

struct CsvCase {
  double gravity = 0, froude = 0, angle = 0;  // [m/s^2], [-], [deg]
  std::size_t position = 0;                   // the impactor position (DEM maps; 0 otherwise)
  char code = '9';                            // page_code of outcome and status
  double depth = 0, end = 0;                  // max depth [R], end time [sqrt(R/g)]; NaN when empty
  double exit_froude = 0, exit_angle = 0;     // ricochets [-], [deg]; NaN when empty or absent
};

// The whole text of a file of a map output directory; ConfigError naming it when it cannot be read.
std::string read_map_file(const std::string& path);

// The cases of map.csv; ConfigError naming the file (and line) when it is missing or malformed.
std::vector<CsvCase> read_map_csv(const std::string& path);

// The outcome codes of map.csv's `outcome` column as the page writes them ('0' ricochet, '1' roll-out,
// '2' full-stop, '3' unresolved, '4' failed, '5' mixed, '9' unknown).
char page_code(const std::string& outcome, const std::string& status);

}  // namespace drft::cli
