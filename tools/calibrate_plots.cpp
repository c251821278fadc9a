#include "calibrate_plots.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cairo_handles.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::calibration {

namespace {

using Surface = cli::CairoSurface;
using Context = cli::CairoContext;

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void write_png(cairo_surface_t* s, const std::string& path) {
  std::string bytes;
  if (cairo_surface_write_to_png_stream(s, append_bytes, &bytes) != CAIRO_STATUS_SUCCESS) {
    throw Error("cannot encode PNG " + path);
  }
  write_file_atomic(path, bytes);
}

void text(cairo_t* cr, const std::string& s, double x, double y, double size, double align_x = 0.0) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - e.x_advance * align_x, y);
  cairo_show_text(cr, s.c_str());
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A rectangular plot area with data ranges.
struct Frame {
  double x0, y0, w, h;      // pixels (top-left, size)
  double xlo, xhi, ylo, yhi;
  double px(double x) const { return x0 + (x - xlo) / (xhi - xlo) * w; }
  double py(double y) const { return y0 + h - (y - ylo) / (yhi - ylo) * h; }
};

void draw_frame(cairo_t* cr, const Frame& f, bool zero_line) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, f.x0, f.y0, f.w, f.h);
  cairo_stroke(cr);
  if (zero_line && f.ylo < 0 && f.yhi > 0) {
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_move_to(cr, f.x0, f.py(0));
    cairo_line_to(cr, f.x0 + f.w, f.py(0));
    cairo_stroke(cr);
  }
}

void beta_colour(std::size_t i, std::size_t n, double& r, double& g, double& b) {
  const double t = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
  r = 0.1 + 0.8 * t;
  g = 0.25 + 0.4 * std::sin(kPi * t);
  b = 0.9 - 0.8 * t;
}

}  // namespace

void plot_force_depth(const Calibration& c, const CalibrationSpec& spec, const std::string& path) {
  const std::size_t nb = spec.beta_deg.size(), ng = spec.gamma_deg.size();
  const double pw = 230, ph = 170, margin = 36;
  const int W = static_cast<int>(margin + ng * (pw + margin)), H = static_cast<int>(70 + nb * (ph + margin + 14));
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H));
  Context cr(cairo_create(s.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  cairo_set_source_rgb(cr.get(), 0, 0, 0);
  text(cr.get(), "Plate force per length vs centre depth (blue: -Fz/L, red: -Fx/L [N/m]; depth [mm]); bold = fit window",
       12, 24, 15);
  text(cr.get(), "rows: beta = " + fmt("%g", spec.beta_deg.front()) + " .. " + fmt("%g", spec.beta_deg.back()) +
                     " deg (top to bottom); columns: gamma = " + fmt("%g", spec.gamma_deg.front()) + " .. " +
                     fmt("%g", spec.gamma_deg.back()) + " deg",
       12, 44, 12);
  const double L = spec.plate.length_m;
  for (const auto& a : c.runs) {
    if (a.run->spec.group != "grid") continue;
    const auto ib = std::find(spec.beta_deg.begin(), spec.beta_deg.end(), a.run->spec.beta_deg) - spec.beta_deg.begin();
    const auto ig = std::find(spec.gamma_deg.begin(), spec.gamma_deg.end(), a.run->spec.gamma_deg) - spec.gamma_deg.begin();
    const auto& smp = a.run->samples;
    if (smp.empty()) continue;
    double zlo = 1e300, zhi = -1e300, flo = 0.0, fhi = 0.0;
    for (const auto& q : smp) {
      zlo = std::min(zlo, q.depth_m * 1e3);
      zhi = std::max(zhi, q.depth_m * 1e3);
      flo = std::min({flo, -q.fz_npm / L, -q.fx_npm / L});
      fhi = std::max({fhi, -q.fz_npm / L, -q.fx_npm / L});
    }
    if (zhi - zlo < 1e-3) {
      zlo -= 1;
      zhi += 1;
    }
    if (fhi - flo <= 0) fhi = flo + 1;
    Frame f{margin + static_cast<double>(ig) * (pw + margin), 64 + static_cast<double>(ib) * (ph + margin + 14), pw, ph,
            zlo, zhi, flo, fhi};
    cairo_t* g = cr.get();
    draw_frame(g, f, true);
    cairo_set_source_rgb(g, 0, 0, 0);
    text(g, "b " + fmt("%g", a.run->spec.beta_deg) + ", g " + fmt("%g", a.run->spec.gamma_deg) + ": az " +
                fmt("%.3g", a.alpha.alpha_z_npm3) + ", ax " + fmt("%.3g", a.alpha.alpha_x_npm3) + " N/m^3",
         f.x0, f.y0 - 4, 10);
    text(g, fmt("%.3g", zlo), f.x0, f.y0 + f.h + 11, 9);
    text(g, fmt("%.3g", zhi), f.x0 + f.w, f.y0 + f.h + 11, 9, 1.0);
    text(g, fmt("%.3g", fhi), f.x0 + 2, f.y0 + 10, 9);
    text(g, fmt("%.3g", flo), f.x0 + 2, f.y0 + f.h - 2, 9);
    const calib::PlateWindow& w = a.run->spec.window;
    for (int comp = 0; comp < 2; ++comp) {
      for (const auto& q : smp) {
        const bool in = w.speed_mps * q.t_s >= w.skip_travel_m && q.depth_m >= w.depth_lo_m && q.depth_m <= w.depth_hi_m;
        const double v = comp == 0 ? -q.fz_npm / L : -q.fx_npm / L;
        if (comp == 0) cairo_set_source_rgba(g, 0.1, 0.3, 0.9, in ? 0.9 : 0.3);
        else cairo_set_source_rgba(g, 0.9, 0.2, 0.1, in ? 0.9 : 0.3);
        cairo_arc(g, f.px(q.depth_m * 1e3), f.py(v), in ? 1.6 : 1.0, 0, 2 * kPi);
        cairo_fill(g);
      }
      if (!a.alpha.valid) continue;
      cairo_set_line_width(g, 1.5);
      cairo_set_source_rgb(g, comp == 0 ? 0.0 : 0.6, 0.0, comp == 0 ? 0.5 : 0.0);
      if (a.alpha.constant_depth) {
        const double m = comp == 0 ? -a.alpha.mz.mean : -a.alpha.mx.mean;
        cairo_move_to(g, f.x0, f.py(m));
        cairo_line_to(g, f.x0 + f.w, f.py(m));
      } else {
        const calib::LineFit& lf = comp == 0 ? a.alpha.fz : a.alpha.fx;
        const double z1 = a.alpha.depth_lo_m, z2 = a.alpha.depth_hi_m;
        cairo_move_to(g, f.px(z1 * 1e3), f.py(-(lf.intercept + lf.slope * z1)));
        cairo_line_to(g, f.px(z2 * 1e3), f.py(-(lf.intercept + lf.slope * z2)));
      }
      cairo_stroke(g);
    }
  }
  cairo_surface_flush(s.get());
  write_png(s.get(), path);
}

void plot_alpha_fit(const Calibration& c, const CalibrationSpec& spec, const std::string& path) {
  const double pw = 520, ph = 380, left = 80, top = 70, gap = 90;
  const int W = static_cast<int>(left + 2 * pw + gap + 150), H = static_cast<int>(top + ph + 70);
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H));
  Context cr(cairo_create(s.get()));
  cairo_t* g = cr.get();
  cairo_set_source_rgb(g, 1, 1, 1);
  cairo_paint(g);
  cairo_set_source_rgb(g, 0, 0, 0);
  text(g, "alpha0(beta, gamma) [kg/m^3]: measured (points, +-1 SE) vs generic Fourier fit (lines); zeta0 = " +
              fmt("%.4g", c.generic.zeta0_kgpm3) + " kg/m^3, R^2 z " + fmt("%.3f", c.generic.r2_z) + ", x " +
              fmt("%.3f", c.generic.r2_x),
       12, 26, 14);
  double lo = 0, hi = 0;
  for (const auto& p : c.table) {
    lo = std::min({lo, p.alpha0_z, p.alpha0_x});
    hi = std::max({hi, p.alpha0_z, p.alpha0_x});
  }
  if (hi <= lo) hi = lo + 1;
  const double pad = 0.08 * (hi - lo);
  const std::size_t nb = spec.beta_deg.size();
  for (int comp = 0; comp < 2; ++comp) {
    Frame f{left + comp * (pw + gap), top, pw, ph, -90, 90, lo - pad, hi + pad};
    draw_frame(g, f, true);
    cairo_set_source_rgb(g, 0, 0, 0);
    text(g, comp == 0 ? "alpha0_z (upward > 0)" : "alpha0_x (against the motion > 0)", f.x0, f.y0 - 8, 13);
    text(g, "gamma [deg]", f.x0 + f.w / 2, f.y0 + f.h + 36, 12, 0.5);
    for (double gt = -90; gt <= 90; gt += 30) {
      text(g, fmt("%g", gt), f.px(gt), f.y0 + f.h + 16, 10, 0.5);
    }
    const double step = std::pow(10.0, std::floor(std::log10((hi - lo) / 2)));
    for (double v = std::ceil((lo - pad) / step) * step; v <= hi + pad; v += step) {
      text(g, fmt("%g", v), f.x0 - 6, f.py(v) + 4, 10, 1.0);
    }
    for (std::size_t ib = 0; ib < nb; ++ib) {
      double r, gg, b;
      beta_colour(ib, nb, r, gg, b);
      cairo_set_source_rgb(g, r, gg, b);
      const double beta = deg_to_rad(spec.beta_deg[ib]);
      cairo_set_line_width(g, 1.5);
      for (int k = 0; k <= 90; ++k) {
        const double gd = -90 + 2.0 * k;
        const calib::AlphaValue v = calib::eval_fourier(c.generic, beta, deg_to_rad(gd));
        const double y = comp == 0 ? v.z : v.x;
        if (k == 0) cairo_move_to(g, f.px(gd), f.py(y));
        else cairo_line_to(g, f.px(gd), f.py(y));
      }
      cairo_stroke(g);
      for (std::size_t i = 0; i < c.table.size(); ++i) {
        const auto& p = c.table[i];
        if (std::fabs(p.beta_rad - beta) > 1e-9) continue;
        const double gd = rad_to_deg(p.gamma_rad);
        const double y = comp == 0 ? p.alpha0_z : p.alpha0_x;
        const double se = comp == 0 ? c.table_se_z[i] : c.table_se_x[i];
        cairo_arc(g, f.px(gd), f.py(y), 3.5, 0, 2 * kPi);
        cairo_fill(g);
        cairo_set_line_width(g, 1.0);
        cairo_move_to(g, f.px(gd), f.py(y - se));
        cairo_line_to(g, f.px(gd), f.py(y + se));
        cairo_stroke(g);
      }
      if (comp == 1) {
        text(g, "beta " + fmt("%g", spec.beta_deg[ib]), f.x0 + f.w + 14, f.y0 + 16 + 18 * static_cast<double>(ib), 12);
      }
    }
  }
  cairo_surface_flush(s.get());
  write_png(s.get(), path);
}

}  // namespace drft::calibration
