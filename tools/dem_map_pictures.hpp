// The pictures of a DEM behaviour map (cairo): map.png and map.svg in the `drft map` colours, one
// panel per gravity, and collapse.png, the chosen cases' trajectories at every gravity overlaid in
// Froude-scaled space. Drawn by `drft dem map` and by drft.dem.map (library drft_plots).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/dem/dem_map.hpp"

namespace drft::cli {

// "Earth   g = 9.81 m/s^2": the gravity's name (capitalised) and value, as the panels are titled.
std::string dem_map_gravity_title(const dem::DemMapSpec& spec, std::size_t g);

// Writes out_dir/map.png, map.svg and (with case trajectories and collapse cases) collapse.png from
// the rows of every case (grid order) and map.json's content (`summary`).
void write_dem_map_pictures(const std::string& out_dir, const dem::DemMapSpec& spec, const MapGrid& cases,
                            const std::vector<MapRow>& rows, const nlohmann::json& summary);

}  // namespace drft::cli
