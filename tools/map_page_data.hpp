// The data of the map explorer page (map.html), read back from map output directories: map.csv
// (every case), map.json (gravities, area fractions, agreement, resolved config) and the reduced
// trajectories (a DRFT map's map_trajectories.json, a DEM map's cases/*/trajectory.csv).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace drft::cli {

// One map directory as the page's "maps" entry. `label` is how the page names the source (the
// directory as given). Throws ConfigError naming the file for a missing or malformed output.
nlohmann::json map_page_entry(const std::string& dir);

// {"format", "generator", "maps": [...]} for one or more directories (a DEM map beside a DRFT map).
nlohmann::json map_page_data(const std::vector<std::string>& dirs);

// The outcome codes of map.csv's `outcome` column as the page writes them ('0' ricochet, '1' roll-out,
// '2' full-stop, '3' unresolved, '4' failed, '5' mixed, '9' unknown).
char page_code(const std::string& outcome, const std::string& status);

}  // namespace drft::cli
