#include "dem_map_pictures.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "map_render.hpp"
#include "trajectory_plot.hpp"

namespace drft::cli {

namespace {

using namespace drft::dem;

std::string in_dir(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

// The grid case nearest to (Fr, angle) at gravity g, position 0.
MapCase nearest_case(const MapGrid& grid, std::size_t g, double froude, double angle) {
  std::size_t fi = 0, ai = 0;
  for (std::size_t k = 0; k < grid.n_froude(); ++k) {
    if (std::fabs(grid.froude()[k] - froude) < std::fabs(grid.froude()[fi] - froude)) fi = k;
  }
  for (std::size_t k = 0; k < grid.n_angle(); ++k) {
    if (std::fabs(grid.angle_deg()[k] - angle) < std::fabs(grid.angle_deg()[ai] - angle)) ai = k;
  }
  return grid.at(grid.index(g, ai, fi, 0));
}

void write_collapse_png(const std::string& out_dir, const DemMapSpec& spec, const MapGrid& grid,
                        const std::vector<MapRow>& rows) {
  std::vector<TrajectoryPanel> panels;
  for (const auto& [fr, angle] : spec.collapse_cases) {
    TrajectoryPanel panel;
    for (std::size_t g = 0; g < grid.n_gravity(); ++g) {
      const MapCase c = nearest_case(grid, g, fr, angle);
      if (g == 0) {
        char t[96];
        std::snprintf(t, sizeof t, "Fr %.3g, %.3g deg (position 0)", c.froude, c.angle_deg);
        panel.title = t;
      }
      TrajectorySeries s;
      s.label = dem_map_gravity_title(spec, g) + ": " + to_string(rows[c.cell].outcome);
      s.path = read_scaled_path(in_dir(out_dir, "cases/" + case_directory_name(spec, c) + "/trajectory.csv"));
      panel.series.push_back(std::move(s));
    }
    panels.push_back(std::move(panel));
  }
  write_trajectory_png(in_dir(out_dir, "collapse.png"),
                       "DEM trajectories at every gravity in Froude-scaled space (x/R, z/R): the paper's collapse",
                       panels, 3);
}

}  // namespace

std::string dem_map_gravity_title(const DemMapSpec& spec, std::size_t g) {
  std::string label = spec.gravity_labels[g];
  if (!label.empty()) label[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(label[0])));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s%sg = %.4g m/s^2", label.c_str(), label.empty() ? "" : "   ", spec.gravities_mps2[g]);
  return buf;
}

void write_dem_map_pictures(const std::string& out_dir, const DemMapSpec& spec, const MapGrid& cases,
                            const std::vector<MapRow>& rows, const nlohmann::json& summary) {
  const MapGrid cells = dem_cell_grid(spec);
  std::vector<CellCode> case_codes(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) case_codes[k] = cell_code(rows[k]);
  const std::vector<CellCode> codes = combine_case_codes(cases, case_codes);
  char head[200];
  std::snprintf(head, sizeof head, "DEM behaviour map: %zu angles x %zu Fr, %d positions per cell%s", cells.n_angle(),
                cells.n_froude(), spec.positions, cells.n_gravity() > 1 ? ", cross-gravity agreement " : "");
  std::string heading = head;
  if (cells.n_gravity() > 1) {
    std::snprintf(head, sizeof head, "%.1f %%", 100.0 * summary["cross_gravity_agreement"]["all"].get<double>());
    heading += head;
  }
  MapPicture pic{&cells, &codes, {}, heading};
  for (std::size_t g = 0; g < cells.n_gravity(); ++g) pic.panel_titles.push_back(dem_map_gravity_title(spec, g));
  write_map_png(in_dir(out_dir, "map.png"), pic);
  write_map_svg(in_dir(out_dir, "map.svg"), pic);
  if (spec.case_trajectories && !spec.collapse_cases.empty()) write_collapse_png(out_dir, spec, cases, rows);
}

}  // namespace drft::cli
