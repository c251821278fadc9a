#include "map_render.hpp"

#include <algorithm>

#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "cairo_handles.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::cli {
namespace {

constexpr double kPanelW = 440, kPanelH = 400;            // plot area [px]
constexpr double kLeft = 78, kRight = 26, kTop = 70, kBottom = 110;

using Surface = CairoSurface;
using Context = CairoContext;

// Axis mapping: grid point k of n is the centre of the k-th of n equal bands.
struct AxisMap {
  double lo, step;  // value at the band edge, band width in value units
  std::size_t n;
  double frac(double v) const { return (v - lo) / (step * static_cast<double>(n)); }
};
AxisMap axis_map(const std::vector<double>& v) {
  const double step = v.size() > 1 ? (v.back() - v.front()) / static_cast<double>(v.size() - 1) : 1.0;
  return {v.front() - 0.5 * step, step, v.size()};
}

void text(cairo_t* cr, const std::string& s, double x, double y, double size, double align_x, double align_y,
          bool vertical = false) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  if (vertical) cairo_rotate(cr, -kPi / 2);
  cairo_move_to(cr, -e.x_advance * align_x, e.height * align_y);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::fabs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

Surface raster(const MapGrid& grid, const std::vector<CellCode>& codes, std::size_t g) {
  const int nf = static_cast<int>(grid.n_froude()), na = static_cast<int>(grid.n_angle());
  Surface img(cairo_image_surface_create(CAIRO_FORMAT_RGB24, nf, na));
  cairo_surface_flush(img.get());
  unsigned char* data = cairo_image_surface_get_data(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  for (int j = 0; j < na; ++j) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(na - 1 - j) * stride);
    for (int i = 0; i < nf; ++i) {
      double r, gg, b;
      outcome_colour(codes[grid.index(g, static_cast<std::size_t>(j), static_cast<std::size_t>(i))], r, gg, b);
      row[i] = (static_cast<std::uint32_t>(std::lround(r * 255)) << 16) |
               (static_cast<std::uint32_t>(std::lround(gg * 255)) << 8) |
               static_cast<std::uint32_t>(std::lround(b * 255));
    }
  }
  cairo_surface_mark_dirty(img.get());
  return img;
}

void draw_ticks_x(cairo_t* cr, const PlotRect& p, const std::vector<double>& v) {
  const AxisMap m = axis_map(v);
  const double step = nice_step(std::max(v.back() - v.front(), 1e-9));
  for (double t = std::ceil(v.front() / step) * step; t <= v.back() + 1e-9 * step; t += step) {
    const double x = p.x + m.frac(t) * p.w;
    cairo_move_to(cr, x, p.y + p.h);
    cairo_line_to(cr, x, p.y + p.h + 6);
    cairo_stroke(cr);
    text(cr, tick_label(t), x, p.y + p.h + 10, 13, 0.5, 1.0);
  }
}

void draw_ticks_y(cairo_t* cr, const PlotRect& p, const std::vector<double>& v) {
  const AxisMap m = axis_map(v);
  const double step = nice_step(std::max(v.back() - v.front(), 1e-9));
  for (double t = std::ceil(v.front() / step) * step; t <= v.back() + 1e-9 * step; t += step) {
    const double y = p.y + p.h - m.frac(t) * p.h;
    cairo_move_to(cr, p.x - 6, y);
    cairo_line_to(cr, p.x, y);
    cairo_stroke(cr);
    text(cr, tick_label(t), p.x - 9, y, 13, 1.0, 0.5);
  }
}

void draw_panel(cairo_t* cr, const PlotRect& p, const MapPicture& pic, std::size_t g) {
  const MapGrid& grid = *pic.grid;
  Surface img = raster(grid, *pic.codes, g);
  cairo_save(cr);
  cairo_rectangle(cr, p.x, p.y, p.w, p.h);
  cairo_clip(cr);
  cairo_translate(cr, p.x, p.y);
  cairo_scale(cr, p.w / static_cast<double>(grid.n_froude()), p.h / static_cast<double>(grid.n_angle()));
  cairo_set_source_surface(cr, img.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);

  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.2);
  cairo_rectangle(cr, p.x, p.y, p.w, p.h);
  cairo_stroke(cr);
  draw_ticks_x(cr, p, g < pic.x_values.size() ? pic.x_values[g] : grid.froude());
  draw_ticks_y(cr, p, pic.y_values.empty() ? grid.angle_deg() : pic.y_values);
  text(cr, pic.x_label, p.x + p.w / 2, p.y + p.h + 34, 14, 0.5, 1.0);
  text(cr, pic.y_label, p.x - 50, p.y + p.h / 2, 14, 0.5, 0.0, true);
  if (g < pic.panel_titles.size()) text(cr, pic.panel_titles[g], p.x + p.w / 2, p.y - 12, 16, 0.5, 0.0);
}

constexpr double kHeadingSize = 17, kLegendSize = 14;
constexpr double kSwatch = 18, kSwatchGap = 8, kLegendGap = 26;

std::vector<std::pair<CellCode, const char*>> legend_items(bool with_mixed) {
  std::vector<std::pair<CellCode, const char*>> items = {{CellCode::FullStop, "full_stop"},
                                                         {CellCode::RollOut, "roll_out"},
                                                         {CellCode::Ricochet, "ricochet"},
                                                         {CellCode::Failed, "unresolved / failed"}};
  if (with_mixed) items.push_back({CellCode::Mixed, "mixed (repeats disagree)"});
  return items;
}

double text_width(cairo_t* cr, const std::string& s, double size) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return std::max(e.x_advance, e.x_bearing + e.width);
}

double legend_item_width(cairo_t* cr, const char* label) {
  return kSwatch + kSwatchGap + text_width(cr, label, kLegendSize) + kLegendGap;
}

bool has_mixed(const MapPicture& pic) {
  return std::find(pic.codes->begin(), pic.codes->end(), CellCode::Mixed) != pic.codes->end();
}

void draw_legend(cairo_t* cr, const PictureLayout& layout, bool with_mixed) {
  const auto items = legend_items(with_mixed);
  const double y = layout.height - 34;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  double total = -kLegendGap;
  for (const auto& it : items) total += legend_item_width(cr, it.second);
  // Aligned with the first panel, moved left when the panels are centred in a wider picture.
  double x = std::max(4.0, std::min(layout.panels.front().x, layout.width - kRight - total));
  for (const auto& it : items) {
    double r, g, b;
    outcome_colour(it.first, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_rectangle(cr, x, y, 18, 18);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    text(cr, it.second, x + kSwatch + kSwatchGap, y + 9, kLegendSize, 0.0, 0.5);
    x += legend_item_width(cr, it.second);
  }
}

void draw(cairo_t* cr, const MapPicture& pic, const PictureLayout& layout) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, pic.heading, layout.width / 2.0, 22, kHeadingSize, 0.5, 0.5);
  for (std::size_t g = 0; g < layout.panels.size(); ++g) draw_panel(cr, layout.panels[g], pic, g);
  draw_legend(cr, layout, has_mixed(pic));
}

cairo_status_t write_to_stream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void check(cairo_status_t s, const std::string& path) {
  if (s != CAIRO_STATUS_SUCCESS) throw Error(path + ": cairo: " + cairo_status_to_string(s));
}

}  // namespace

PictureLayout picture_layout(std::size_t panels, double min_width) {
  PictureLayout l;
  const std::size_t n = std::max<std::size_t>(1, panels);
  const double panels_width = static_cast<double>(n) * (kLeft + kPanelW + kRight);
  l.width = static_cast<int>(std::ceil(std::max(panels_width, min_width)));
  l.height = static_cast<int>(kTop + kPanelH + kBottom);
  const double x0 = std::floor(0.5 * (l.width - panels_width));  // panels centred in a wider picture
  for (std::size_t k = 0; k < n; ++k) {
    l.panels.push_back({x0 + static_cast<double>(k) * (kLeft + kPanelW + kRight) + kLeft, kTop, kPanelW, kPanelH});
  }
  return l;
}

double picture_min_width(const MapPicture& picture) {
  // Measured with the fonts the picture is drawn with, on a scratch surface.
  Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
  Context cr(cairo_create(scratch.get()));
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double heading = text_width(cr.get(), picture.heading, kHeadingSize) + 2 * kRight;
  double legend = 0;
  for (const auto& it : legend_items(has_mixed(picture))) legend += legend_item_width(cr.get(), it.second);
  legend += kLeft + kRight - kLegendGap;
  double titles = 0;
  for (const auto& t : picture.panel_titles) titles = std::max(titles, text_width(cr.get(), t, 16) + kLeft + kRight);
  return std::max({heading, legend, titles});
}

PictureLayout picture_layout(const MapPicture& picture) {
  return picture_layout(picture.grid->n_gravity(), picture_min_width(picture));
}

void cell_centre(const PictureLayout& layout, const MapGrid& grid, std::size_t g, std::size_t angle,
                 std::size_t froude, double& x, double& y) {
  const PlotRect& p = layout.panels[g];
  x = p.x + (static_cast<double>(froude) + 0.5) * p.w / static_cast<double>(grid.n_froude());
  y = p.y + p.h - (static_cast<double>(angle) + 0.5) * p.h / static_cast<double>(grid.n_angle());
}

double nice_step(double span) {
  const double raw = span / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

void outcome_colour(CellCode c, double& r, double& g, double& b) {
  switch (c) {
    case CellCode::FullStop: r = 0, g = 0, b = 0; return;
    case CellCode::RollOut: r = 1.0, g = 140.0 / 255, b = 0; return;  // #ff8c00
    case CellCode::Ricochet: r = 1, g = 1, b = 1; return;
    case CellCode::Unresolved:
    case CellCode::Failed: r = 220.0 / 255, g = 20.0 / 255, b = 20.0 / 255; return;  // #dc1414
    case CellCode::Mixed: r = 150.0 / 255, g = 150.0 / 255, b = 150.0 / 255; return;  // #969696
    case CellCode::Unknown: r = g = b = 0.9; return;  // light grey: no outcome (for instance agreement in drft compare)
  }
  r = g = b = 0.6;
}

void write_map_png(const std::string& path, const MapPicture& picture) {
  const PictureLayout layout = picture_layout(picture);
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, layout.width, layout.height));
  check(cairo_surface_status(s.get()), path);
  {
    Context cr(cairo_create(s.get()));
    draw(cr.get(), picture, layout);
    check(cairo_status(cr.get()), path);
  }
  AtomicFile f(path);
  check(cairo_surface_write_to_png_stream(s.get(), write_to_stream, &f.stream()), path);
  f.commit();
}

void write_map_svg(const std::string& path, const MapPicture& picture) {
  const PictureLayout layout = picture_layout(picture);
  AtomicFile f(path);
  {
    Surface s(cairo_svg_surface_create_for_stream(write_to_stream, &f.stream(), layout.width, layout.height));
    check(cairo_surface_status(s.get()), path);
    Context cr(cairo_create(s.get()));
    draw(cr.get(), picture, layout);
    check(cairo_status(cr.get()), path);
    cr.reset();
    cairo_surface_finish(s.get());
    check(cairo_surface_status(s.get()), path);
  }
  f.commit();
}

}  // namespace drft::cli
