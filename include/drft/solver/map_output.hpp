// map.json of a DRFT map (docs/maps.md, Outputs); map.csv is written by the campaign's MapCsvWriter.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "drft/campaign/map_csv.hpp"
#include "drft/campaign/map_builder.hpp"
#include "drft/campaign/map_stats.hpp"
#include "drft/solver/map_spec.hpp"

namespace drft {

nlohmann::json map_summary_json(const MapSpec& spec, const MapGrid& grid, const MapResult& result,
                                const MapStats& stats, const MapRunInfo& info);

}  // namespace drft
