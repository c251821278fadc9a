#include "trajectory_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cairo_handles.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"

namespace drft::cli {

namespace {

constexpr double kPanelW = 420, kPanelH = 300, kMarginL = 60, kMarginT = 60, kGapX = 80, kGapY = 80;

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void text(cairo_t* cr, const std::string& s, double x, double y, double size, double align_x) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - e.x_advance * align_x, y);
  cairo_show_text(cr, s.c_str());
}

void series_colour(std::size_t i, double& r, double& g, double& b) {
  static const double c[][3] = {{0.0, 0.2, 0.8}, {0.85, 0.3, 0.0}, {0.0, 0.6, 0.2}, {0.6, 0.0, 0.6}, {0.4, 0.4, 0.4}};
  const auto& k = c[i % 5];
  r = k[0], g = k[1], b = k[2];
}

struct Box {
  double xlo = 0, xhi = 1, zlo = -1, zhi = 1;
};

Box bounds(const TrajectoryPanel& p) {
  Box b{1e300, -1e300, -1.5, 1e-9};
  for (const auto& s : p.series) {
    for (double x : s.path.x_over_radius) b.xlo = std::min(b.xlo, x), b.xhi = std::max(b.xhi, x);
    for (double z : s.path.z_over_radius) b.zlo = std::min(b.zlo, z - 1.0), b.zhi = std::max(b.zhi, z + 1.0);
  }
  if (!(b.xhi > b.xlo)) b.xlo = -1, b.xhi = 1;
  const double pad = 0.05 * (b.xhi - b.xlo);
  b.xlo -= pad + 1.0, b.xhi += pad + 1.0;
  return b;
}

void draw_panel(cairo_t* cr, const TrajectoryPanel& p, double x0, double y0) {
  const Box b = bounds(p);
  const double scale = std::min(kPanelW / (b.xhi - b.xlo), kPanelH / (b.zhi - b.zlo));  // equal aspect [px per R]
  auto px = [&](double x) { return x0 + (x - b.xlo) * scale; };
  auto pz = [&](double z) { return y0 + (z - b.zlo) * scale; };  // z down: grows downward
  cairo_set_source_rgb(cr, 0.93, 0.88, 0.78);  // the bed below the surface
  cairo_rectangle(cr, x0, pz(0.0), kPanelW, std::max(0.0, y0 + kPanelH - pz(0.0)));
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0, y0, kPanelW, kPanelH);
  cairo_stroke(cr);
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const TrajectorySeries& s = p.series[k];
    double r, g, bl;
    series_colour(k, r, g, bl);
    cairo_set_source_rgb(cr, r, g, bl);
    cairo_set_line_width(cr, k == 0 ? 2.5 : 1.5);
    for (std::size_t i = 0; i < s.path.x_over_radius.size(); ++i) {
      const double X = px(s.path.x_over_radius[i]), Z = pz(s.path.z_over_radius[i]);
      if (i == 0) cairo_move_to(cr, X, Z); else cairo_line_to(cr, X, Z);
    }
    cairo_stroke(cr);
    if (!s.path.x_over_radius.empty()) {  // the disc at its last position, for scale
      const double X = px(s.path.x_over_radius.back()), Z = pz(s.path.z_over_radius.back());
      cairo_arc(cr, X, Z, scale, 0, 2 * M_PI);
      cairo_stroke(cr);
    }
    text(cr, s.label, x0 + 8, y0 + 18 + 16 * static_cast<double>(k), 13, 0.0);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, p.title, x0 + kPanelW / 2, y0 - 10, 15, 0.5);
  char buf[64];
  std::snprintf(buf, sizeof buf, "x/R  %.3g .. %.3g", b.xlo, b.xhi);
  text(cr, buf, x0 + kPanelW / 2, y0 + kPanelH + 20, 12, 0.5);
  std::snprintf(buf, sizeof buf, "centre z/R (down)  %.3g .. %.3g; surface z = 0 (shaded: bed)", b.zlo, b.zhi);
  text(cr, buf, x0 + kPanelW / 2, y0 + kPanelH + 36, 12, 0.5);
}

}  // namespace

void write_trajectory_png(const std::string& path, const std::string& heading,
                          const std::vector<TrajectoryPanel>& panels, std::size_t columns) {
  const std::size_t cols = std::max<std::size_t>(1, std::min(columns, panels.size()));
  const std::size_t rows = (panels.size() + cols - 1) / cols;
  const int w = static_cast<int>(kMarginL + static_cast<double>(cols) * (kPanelW + kGapX));
  const int h = static_cast<int>(kMarginT + static_cast<double>(std::max<std::size_t>(rows, 1)) * (kPanelH + kGapY));
  CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
  CairoContext cr(cairo_create(surface.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr.get(), 0, 0, 0);
  text(cr.get(), heading, w / 2.0, 28, 17, 0.5);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const double x0 = kMarginL + static_cast<double>(k % cols) * (kPanelW + kGapX);
    const double y0 = kMarginT + 10 + static_cast<double>(k / cols) * (kPanelH + kGapY);
    draw_panel(cr.get(), panels[k], x0, y0);
  }
  std::string bytes;
  if (cairo_surface_write_to_png_stream(surface.get(), append_bytes, &bytes) != CAIRO_STATUS_SUCCESS) {
    throw Error("cannot encode PNG " + path);
  }
  write_file_atomic(path, bytes);
}

}  // namespace drft::cli
