// Pictures of a behaviour map with cairo: one panel per gravity side by side, Fr on x,
// launch angle on y; full-stop black, roll-out orange, ricochet white (the seed paper's
// colours), unresolved or failed red; labelled axes and a legend.
#pragma once

#include <string>
#include <vector>

#include "drft/campaign/map_grid.hpp"
#include "drft/campaign/map_row.hpp"

namespace drft::cli {

struct MapPicture {
  const MapGrid* grid = nullptr;
  const std::vector<CellCode>* codes = nullptr;
  std::vector<std::string> panel_titles;  // one per gravity
  std::string heading;
  std::string x_label = "Froude number Fr = v / sqrt(g R)  [-]";
  std::string y_label = "launch angle  [deg]";
  // The values the ticks show, one per grid column of each panel (a speed axis: each panel's
  // speeds) and per grid row; empty: the grid's Fr and angle values.
  std::vector<std::vector<double>> x_values{};
  std::vector<double> y_values{};
};

struct PlotRect {
  double x = 0, y = 0, w = 0, h = 0;  // plot area of one panel [px], y down
};

struct PictureLayout {
  int width = 0, height = 0;  // [px]
  std::vector<PlotRect> panels;
};

// Panels side by side, centred in a picture at least `min_width` wide [px].
PictureLayout picture_layout(std::size_t panels, double min_width = 0);
// The width the heading, the panel titles and the legend need, measured with the picture's fonts [px].
double picture_min_width(const MapPicture& picture);
// The layout of a picture: wide enough for its measured text, for any panel count.
PictureLayout picture_layout(const MapPicture& picture);
// Pixel (x, y) at the centre of a cell's rectangle.
void cell_centre(const PictureLayout& layout, const MapGrid& grid, std::size_t g, std::size_t angle,
                 std::size_t froude, double& x, double& y);
// Colour of an outcome, 0..1 RGB.
void outcome_colour(CellCode c, double& r, double& g, double& b);

// A round tick spacing (1, 2, 2.5 or 5 x 10^k) giving about five ticks over `span`.
double nice_step(double span);

// Both written atomically (temporary name, then rename). Throw Error on failure.
void write_map_png(const std::string& path, const MapPicture& picture);
void write_map_svg(const std::string& path, const MapPicture& picture);

}  // namespace drft::cli
