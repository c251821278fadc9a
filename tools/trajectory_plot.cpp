#include "trajectory_plot.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cairo_handles.hpp"
#include "map_render.hpp"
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

// The data window of a panel: u across (x/R or scaled time), z down (z/R).
struct Box {
  double ulo = 0, uhi = 1, zlo = -1, zhi = 1;
};

const std::vector<double>& across(const TrajectoryPanel& p, const TrajectorySeries& s) {
  return p.kind == PanelKind::Path ? s.path.x_over_radius : s.path.t_scaled;
}

Box bounds(const TrajectoryPanel& p) {
  const bool path = p.kind == PanelKind::Path;
  const double zpad = path ? 1.0 : 0.3;  // a path panel shows the whole disc
  Box b{1e300, -1e300, path ? -1.5 : -0.5, 1e-9};
  for (const auto& s : p.series) {
    for (double u : across(p, s)) b.ulo = std::min(b.ulo, u), b.uhi = std::max(b.uhi, u);
    for (double z : s.path.z_over_radius) b.zlo = std::min(b.zlo, z - zpad), b.zhi = std::max(b.zhi, z + zpad);
  }
  if (!(b.uhi > b.ulo)) b.ulo = -1, b.uhi = 1;
  const double pad = 0.05 * (b.uhi - b.ulo) + (path ? 1.0 : 0.0);
  b.ulo -= path ? pad : 0.0, b.uhi += pad;
  return b;
}

// Pixel mapping of a panel: equal aspect for a path, filling the panel for depth against time.
struct Frame {
  double x0, y0, su, sz;
  Box b;
  double px(double u) const { return x0 + (u - b.ulo) * su; }
  double pz(double z) const { return y0 + (z - b.zlo) * sz; }  // z down: grows downward
};

Frame frame(const TrajectoryPanel& p, double x0, double y0) {
  const Box b = bounds(p);
  const double su = kPanelW / (b.uhi - b.ulo), sz = kPanelH / (b.zhi - b.zlo);
  if (p.kind == PanelKind::Path) {
    const double s = std::min(su, sz);  // [px per R]
    return {x0, y0, s, s, b};
  }
  return {x0, y0, su, sz, b};
}

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::fabs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

void draw_ticks(cairo_t* cr, const Frame& f) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  const double u_hi = f.b.ulo + kPanelW / f.su, z_hi = f.b.zlo + kPanelH / f.sz;  // the visible extent
  const double us = nice_step(u_hi - f.b.ulo), zs = nice_step(z_hi - f.b.zlo);
  for (double u = std::ceil(f.b.ulo / us) * us; u <= u_hi; u += us) {
    cairo_move_to(cr, f.px(u), f.y0 + kPanelH);
    cairo_line_to(cr, f.px(u), f.y0 + kPanelH + 5);
    cairo_stroke(cr);
    text(cr, tick_label(u), f.px(u), f.y0 + kPanelH + 17, 11, 0.5);
  }
  for (double z = std::ceil(f.b.zlo / zs) * zs; z <= z_hi; z += zs) {
    cairo_move_to(cr, f.x0 - 5, f.pz(z));
    cairo_line_to(cr, f.x0, f.pz(z));
    cairo_stroke(cr);
    text(cr, tick_label(z), f.x0 - 8, f.pz(z) + 4, 11, 1.0);
  }
}

// The bed below the surface (shaded), the surface line z = 0 and the border.
void draw_background(cairo_t* cr, const Frame& f) {
  const double surface = std::clamp(f.pz(0.0), f.y0, f.y0 + kPanelH);
  cairo_set_source_rgb(cr, 0.93, 0.88, 0.78);
  cairo_rectangle(cr, f.x0, surface, kPanelW, f.y0 + kPanelH - surface);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.45, 0.35, 0.2);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, f.x0, surface);
  cairo_line_to(cr, f.x0 + kPanelW, surface);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, f.x0, f.y0, kPanelW, kPanelH);
  cairo_stroke(cr);
}

void draw_series(cairo_t* cr, const TrajectoryPanel& p, const Frame& f, std::size_t k) {
  const TrajectorySeries& s = p.series[k];
  const std::vector<double>& u = across(p, s);
  const std::vector<double>& z = s.path.z_over_radius;
  double r, g, bl;
  series_colour(k, r, g, bl);
  cairo_set_source_rgb(cr, r, g, bl);
  cairo_set_line_width(cr, k == 0 ? 2.5 : 1.5);
  const double dash[] = {6.0 + 2.0 * static_cast<double>(k % 3), 4.0};  // paths on top of each other stay visible
  cairo_set_dash(cr, dash, k == 0 ? 0 : 2, 0.0);
  for (std::size_t i = 0; i < u.size() && i < z.size(); ++i) {
    if (i == 0) cairo_move_to(cr, f.px(u[i]), f.pz(z[i])); else cairo_line_to(cr, f.px(u[i]), f.pz(z[i]));
  }
  cairo_stroke(cr);
  if (p.kind == PanelKind::Path && !u.empty()) {  // the disc at its last position, for scale
    cairo_arc(cr, f.px(u.back()), f.pz(z.back()), f.su, 0, 2 * M_PI);
    cairo_stroke(cr);
  }
  const double ly = f.y0 + 18 + 16 * static_cast<double>(k);  // legend: a line of the colour, the label
  cairo_move_to(cr, f.x0 + 8, ly - 4);
  cairo_line_to(cr, f.x0 + 26, ly - 4);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  text(cr, s.label, f.x0 + 32, ly, 13, 0.0);
}

void axis_labels(cairo_t* cr, const TrajectoryPanel& p, const Frame& f) {
  const double cx = f.x0 + kPanelW / 2, y = f.y0 + kPanelH;
  if (p.kind == PanelKind::Path) {
    text(cr, "x/R", cx, y + 33, 12, 0.5);
    text(cr, "centre z/R (down); surface z = 0 (shaded: bed)", cx, y + 49, 12, 0.5);
    return;
  }
  text(cr, "scaled time t / sqrt(R/g)", cx, y + 33, 12, 0.5);
  text(cr, "centre depth z/R (down); surface z = 0 (shaded: bed)", cx, y + 49, 12, 0.5);
}

void draw_panel(cairo_t* cr, const TrajectoryPanel& p, double x0, double y0) {
  const Frame f = frame(p, x0, y0);
  draw_background(cr, f);
  cairo_save(cr);
  cairo_rectangle(cr, x0, y0, kPanelW, kPanelH);
  cairo_clip(cr);
  for (std::size_t k = 0; k < p.series.size(); ++k) draw_series(cr, p, f, k);
  cairo_restore(cr);
  draw_ticks(cr, f);
  text(cr, p.title, x0 + kPanelW / 2, y0 - 10, 15, 0.5);
  axis_labels(cr, p, f);
}

void draw(cairo_t* cr, int w, const std::string& heading, const std::vector<TrajectoryPanel>& panels,
          std::size_t cols) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, heading, w / 2.0, 28, 17, 0.5);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const double x0 = kMarginL + static_cast<double>(k % cols) * (kPanelW + kGapX);
    const double y0 = kMarginT + 10 + static_cast<double>(k / cols) * (kPanelH + kGapY);
    draw_panel(cr, panels[k], x0, y0);
  }
}

std::size_t column_count(std::size_t panels, std::size_t columns) {
  return std::max<std::size_t>(1, std::min(columns, panels));
}

void check(cairo_status_t s, const std::string& path) {
  if (s != CAIRO_STATUS_SUCCESS) throw Error(path + ": cairo: " + cairo_status_to_string(s));
}

std::string render(PictureFormat format, const std::string& path, const std::string& heading,
                   const std::vector<TrajectoryPanel>& panels, std::size_t columns) {
  int w = 0, h = 0;
  trajectory_picture_size(panels.size(), columns, w, h);
  std::string bytes;
  CairoSurface surface(format == PictureFormat::Png
                           ? cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h)
                           : cairo_svg_surface_create_for_stream(append_bytes, &bytes, w, h));
  check(cairo_surface_status(surface.get()), path);
  {
    CairoContext cr(cairo_create(surface.get()));
    draw(cr.get(), w, heading, panels, column_count(panels.size(), columns));
    check(cairo_status(cr.get()), path);
  }
  if (format == PictureFormat::Png) {
    check(cairo_surface_write_to_png_stream(surface.get(), append_bytes, &bytes), path);
  } else {
    cairo_surface_finish(surface.get());
    check(cairo_surface_status(surface.get()), path);
  }
  return bytes;
}

}  // namespace

void trajectory_picture_size(std::size_t panels, std::size_t columns, int& width, int& height) {
  const std::size_t cols = column_count(panels, columns);
  const std::size_t rows = std::max<std::size_t>(1, (panels + cols - 1) / cols);
  width = static_cast<int>(kMarginL + static_cast<double>(cols) * (kPanelW + kGapX));
  height = static_cast<int>(kMarginT + static_cast<double>(rows) * (kPanelH + kGapY));
}

void write_trajectory_picture(const std::string& path, PictureFormat format, const std::string& heading,
                              const std::vector<TrajectoryPanel>& panels, std::size_t columns) {
  write_file_atomic(path, render(format, path, heading, panels, columns));
}

void write_trajectory_png(const std::string& path, const std::string& heading,
                          const std::vector<TrajectoryPanel>& panels, std::size_t columns) {
  write_trajectory_picture(path, PictureFormat::Png, heading, panels, columns);
}

void label_series(std::vector<TrajectorySeries>& series, const std::vector<std::string>& names,
                  const std::vector<std::string>& labels) {
  std::vector<std::string> given;  // the labels before any change
  for (const TrajectorySeries& t : series) given.push_back(t.label);
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (!labels.empty()) {
      series[k].label = labels[k];
    } else if (std::count(given.begin(), given.end(), given[k]) > 1) {
      series[k].label = names[k] + ": " + given[k];
    }
  }
}

}  // namespace drft::cli
