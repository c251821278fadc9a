// Line and mean fits with serial-correlation-corrected errors, the plate-run
// alpha estimator, the inertial number and the lambda fit (calibration.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "drft/dem/calibration.hpp"

namespace drft::dem::calib {

namespace {

// Lag-1 autocorrelation of a residual series, clamped to [0, 0.95].
double lag1_autocorrelation(const std::vector<double>& r) {
  if (r.size() < 3) return 0.0;
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    den += r[i] * r[i];
    if (i + 1 < r.size()) num += r[i] * r[i + 1];
  }
  if (den <= 0.0) return 0.0;
  return std::clamp(num / den, 0.0, 0.95);
}

double effective_count(int n, double r1) { return n * (1.0 - r1) / (1.0 + r1); }

}  // namespace

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  const std::size_t n = std::min(x.size(), y.size());
  f.n = static_cast<int>(n);
  if (n < 3) return f;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0.0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  std::vector<double> res(n);
  double rss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    res[i] = y[i] - (f.intercept + f.slope * x[i]);
    rss += res[i] * res[i];
  }
  f.r2 = syy > 0.0 ? 1.0 - rss / syy : 1.0;
  f.residual_rms = std::sqrt(rss / static_cast<double>(n));
  f.lag1 = lag1_autocorrelation(res);
  f.n_eff = effective_count(f.n, f.lag1);
  const double s2 = rss / static_cast<double>(n - 2);
  // Variance inflation for correlated residuals; with fewer than 3 effective points the
  // factor is capped (the error is then only indicative).
  const double inflate = (f.n - 2.0) / std::max(f.n_eff - 2.0, 1.0);
  f.slope_se = std::sqrt(s2 / sxx * inflate);
  f.intercept_se = std::sqrt(s2 * (1.0 / static_cast<double>(n) + mx * mx / sxx) * inflate);
  f.valid = true;
  return f;
}

MeanFit fit_mean(const std::vector<double>& y) {
  MeanFit f;
  f.n = static_cast<int>(y.size());
  if (f.n < 2) return f;
  double m = 0.0;
  for (double v : y) m += v;
  m /= f.n;
  std::vector<double> res(y.size());
  double ss = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    res[i] = y[i] - m;
    ss += res[i] * res[i];
  }
  f.mean = m;
  f.lag1 = lag1_autocorrelation(res);
  f.n_eff = effective_count(f.n, f.lag1);
  const double var = ss / (f.n - 1.0);
  f.se = std::sqrt(var / std::max(f.n_eff, 1.0));
  f.valid = true;
  return f;
}

PlateAlpha fit_plate_alpha(const std::vector<IntrusionSample>& samples, double length_m, const PlateWindow& w,
                           bool constant_depth) {
  PlateAlpha a;
  a.constant_depth = constant_depth;
  std::vector<double> depth, fx, fz;
  double lo = 1e300, hi = -1e300;
  for (const auto& s : samples) {
    const double travel = w.speed_mps * s.t_s;
    if (travel < w.skip_travel_m) continue;
    if (s.depth_m < w.depth_lo_m || s.depth_m > w.depth_hi_m) continue;
    depth.push_back(s.depth_m);
    fx.push_back(s.fx_npm / length_m);
    fz.push_back(s.fz_npm / length_m);
    lo = std::min(lo, s.depth_m);
    hi = std::max(hi, s.depth_m);
  }
  a.samples = static_cast<int>(depth.size());
  if (a.samples == 0) return a;
  a.depth_lo_m = lo;
  a.depth_hi_m = hi;
  double md = 0.0;
  for (double d : depth) md += d;
  a.mean_depth_m = md / a.samples;
  if (constant_depth) {
    a.mx = fit_mean(fx);
    a.mz = fit_mean(fz);
    if (!a.mx.valid || !(a.mean_depth_m > 0.0)) return a;
    a.alpha_x_npm3 = -a.mx.mean / a.mean_depth_m;
    a.alpha_z_npm3 = -a.mz.mean / a.mean_depth_m;
    a.se_x_npm3 = a.mx.se / a.mean_depth_m;
    a.se_z_npm3 = a.mz.se / a.mean_depth_m;
    a.valid = true;
  } else {
    a.fx = fit_line(depth, fx);
    a.fz = fit_line(depth, fz);
    if (!a.fx.valid || !a.fz.valid) return a;
    a.alpha_x_npm3 = -a.fx.slope;
    a.alpha_z_npm3 = -a.fz.slope;
    a.se_x_npm3 = a.fx.slope_se;
    a.se_z_npm3 = a.fz.slope_se;
    a.valid = true;
  }
  return a;
}

double inertial_number(double speed_mps, double length_m, double d_m, double phi, double g, double depth_m) {
  if (!(depth_m > 0.0) || !(phi > 0.0) || !(g > 0.0)) return INFINITY;
  return speed_mps / length_m * d_m / std::sqrt(phi * g * depth_m);
}

LambdaFit fit_lambda(const std::vector<LambdaRun>& runs, double rho) {
  LambdaFit f;
  if (runs.empty() || !(rho > 0.0)) return f;
  double swxx = 0.0, swxy = 0.0;
  for (const auto& r : runs) {
    const double x = r.speed_mps * r.speed_mps;
    const double w = r.excess_se_npm2 > 0.0 ? 1.0 / (r.excess_se_npm2 * r.excess_se_npm2) : 1.0;
    swxx += w * x * x;
    swxy += w * x * r.excess_npm2;
    f.per_run_lambda.push_back(x > 0.0 ? r.excess_npm2 / (rho * x) : 0.0);
  }
  if (!(swxx > 0.0)) return f;
  f.lambda_rho_kgpm3 = swxy / swxx;
  double chi2 = 0.0, ss_res = 0.0, ss_tot = 0.0, mean = 0.0;
  for (const auto& r : runs) mean += r.excess_npm2;
  mean /= static_cast<double>(runs.size());
  for (const auto& r : runs) {
    const double x = r.speed_mps * r.speed_mps;
    const double res = r.excess_npm2 - f.lambda_rho_kgpm3 * x;
    const double w = r.excess_se_npm2 > 0.0 ? 1.0 / (r.excess_se_npm2 * r.excess_se_npm2) : 1.0;
    chi2 += w * res * res;
    ss_res += res * res;
    ss_tot += (r.excess_npm2 - mean) * (r.excess_npm2 - mean);
  }
  const std::size_t dof = runs.size() > 1 ? runs.size() - 1 : 1;
  f.reduced_chi2 = chi2 / static_cast<double>(dof);
  f.lambda_rho_se_kgpm3 = std::sqrt(1.0 / swxx) * std::sqrt(std::max(1.0, f.reduced_chi2));
  f.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 1.0;
  f.lambda = f.lambda_rho_kgpm3 / rho;
  f.lambda_se = f.lambda_rho_se_kgpm3 / rho;
  f.valid = true;
  return f;
}

LambdaPowerFit fit_lambda_power(const std::vector<LambdaRun>& runs, double rho) {
  LambdaPowerFit f;
  std::vector<double> x, y, w;
  double log_fr_sum = 0.0;
  for (const auto& r : runs) {
    const double v2 = r.speed_mps * r.speed_mps;
    const double lam = r.excess_npm2 / (rho * v2);
    if (!(lam > 0.0) || !(r.froude > 0.0)) {
      f.reason = "a run with lambda <= 0 (no power law through it)";
      return f;
    }
    const double se_log = r.excess_se_npm2 > 0.0 ? r.excess_se_npm2 / r.excess_npm2 : 1.0;
    x.push_back(std::log(r.froude));
    y.push_back(std::log(lam));
    w.push_back(1.0 / (se_log * se_log));
    log_fr_sum += x.back();
  }
  if (x.size() < 2) {
    f.reason = "fewer than 2 lambda runs";
    return f;
  }
  f.reference_froude = std::exp(log_fr_sum / static_cast<double>(x.size()));
  const double x0 = std::log(f.reference_froude);
  double sw = 0, swx = 0, swy = 0, swxx = 0, swxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double xi = x[i] - x0;
    sw += w[i];
    swx += w[i] * xi;
    swy += w[i] * y[i];
    swxx += w[i] * xi * xi;
    swxy += w[i] * xi * y[i];
  }
  const double det = sw * swxx - swx * swx;
  if (!(det > 0.0)) {
    f.reason = "the lambda runs share one Froude number";
    return f;
  }
  const double slope = (sw * swxy - swx * swy) / det, intercept = (swxx * swy - swx * swxy) / det;
  double chi2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double res = y[i] - intercept - slope * (x[i] - x0);
    chi2 += w[i] * res * res;
  }
  const double dof = x.size() > 2 ? static_cast<double>(x.size() - 2) : 1.0;
  f.reduced_chi2 = chi2 / dof;
  const double scale = std::sqrt(std::max(1.0, f.reduced_chi2));
  f.exponent = -slope;
  f.exponent_se = std::sqrt(sw / det) * scale;
  f.lambda_ref = std::exp(intercept);
  f.lambda_ref_se = f.lambda_ref * std::sqrt(swxx / det) * scale;
  f.valid = true;
  return f;
}

ReplicaMean combine_replicas(const std::vector<double>& values, const std::vector<double>& se) {
  ReplicaMean m;
  m.n = static_cast<int>(values.size());
  if (m.n == 0) {
    m.mean = m.sd = m.se_fits = m.se_spread = m.se = std::numeric_limits<double>::quiet_NaN();
    return m;
  }
  double sum = 0.0, var_fits = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    const double s = i < se.size() ? se[i] : 0.0;
    var_fits += s * s;
  }
  m.mean = sum / m.n;
  m.se_fits = m.n == 1 ? std::fabs(se.empty() ? 0.0 : se[0]) : std::sqrt(var_fits) / m.n;
  if (m.n >= 2) {
    double ss = 0.0;
    for (double v : values) ss += (v - m.mean) * (v - m.mean);
    m.sd = std::sqrt(ss / (m.n - 1));
    m.se_spread = m.sd / std::sqrt(static_cast<double>(m.n));
  }
  m.se = std::max(m.se_fits, m.se_spread);
  return m;
}

}  // namespace drft::dem::calib
