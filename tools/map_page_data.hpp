// The data of the map explorer page (map.html), read back from map output directories: map.csv
// (every case), map.json (gravities, area fractions, agreement, resolved config) and the reduced
// trajectories (a DRFT map's map_trajectories.json, a DEM map's cases/*/trajectory.csv).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "map_csv_read.hpp"  // page_code

namespace drft::cli {

// One map directory as the page's "maps" entry. `label` is how the page names the source (the
// directory as given). Throws ConfigError naming the file for a missing or malformed output.
nlohmann::json map_page_entry(const std::string& dir);

// {"format", "generator", "maps": [...]} for one or more directories (a DEM map beside a DRFT map).
nlohmann::json map_page_data(const std::vector<std::string>& dirs);


}  // namespace drft::cli
