#include "arc_order.hpp"

#include <algorithm>
#include <cmath>

#include "drft/common/units.hpp"
#include "fast_trig.hpp"

namespace drft::detail {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

// Add the two angles psi0 + theta and psi0 + pi - theta with sin(theta) = q (|q| <= 1).
void add_sine_pair(ArcFeatures& f, double psi0, double q) {
  const double theta = std::asin(q);
  f.kink[f.n_kinks++] = psi0 + theta;
  f.kink[f.n_kinks++] = psi0 + kPi - theta;
}

// Is some angle + 2 pi k strictly inside (lo, hi)? (A kink at an end does not slow the rule.)
bool inside(double angle, double lo, double hi) {
  const double a = angle + kTwoPi * std::floor((lo - angle) / kTwoPi + 1.0);
  return a > lo && a < hi;
}

// Bernstein-ellipse parameter of the point (x, y) for the interval [mid - hw, mid + hw]: the ellipse
// with foci at the ends through the point has semi-major axis a = (d1 + d2) / 2 (distances to the
// foci), and rho = a + sqrt(a^2 - 1), in units of hw.
double ellipse_rho(double x, double y, double mid, double hw) {
  const double u = (x - mid) / hw, v = y / hw;
  const double a = 0.5 * (std::sqrt((u - 1) * (u - 1) + v * v) + std::sqrt((u + 1) * (u + 1) + v * v));
  return a + std::sqrt(a * a - 1.0);
}

}  // namespace

ArcFeatures arc_features(double vx, double vz, double omega, double psi_v, double v_reg, bool inertial) {
  ArcFeatures f;
  const double vc = std::sqrt(vx * vx + vz * vz);
  f.reducible = !(vc < 20.0 * v_reg);
  if (!f.reducible) return f;
  if (inertial) {  // v_n = v_c cos(psi - psi_v) = 0
    f.kink[f.n_kinks++] = psi_v + kPi / 2;
    f.kink[f.n_kinks++] = psi_v - kPi / 2;
    f.n_normal_kinks = 2;
  }
  if (omega == 0.0) return f;  // uniform element velocity: nothing but the smooth part
  // Element velocity (vx - omega sin psi, vz + omega cos psi); speed^2 = vc^2 + omega^2 - 2 omega vc sin(psi - psi_v).
  if (std::fabs(vx) <= std::fabs(omega)) add_sine_pair(f, 0.0, vx / omega);
  if (vc == 0.0) return f;
  const double twice = 2.0 * omega * vc;
  const double ramp = (vc * vc + omega * omega - v_reg * v_reg) / twice;
  if (v_reg > 0 && std::fabs(ramp) <= 1.0) add_sine_pair(f, psi_v, ramp);
  const double a = (vc * vc + omega * omega) / twice;  // |a| >= 1
  f.pole_re = psi_v + std::copysign(kPi / 2, a);
  if (std::fabs(a) > 1.0) {
    f.pole = true;
    f.pole_im = std::acosh(std::fabs(a));
  } else {
    f.kink[f.n_kinks++] = f.pole_re;  // rolling without slip: the speed vanishes on the arc
  }
  return f;
}

std::vector<double> pole_rho_minima(int n_max) {
  std::vector<double> rho(static_cast<std::size_t>(std::max(0, n_max)) + 1, HUGE_VAL);
  for (int n = 1; n <= n_max; ++n) rho[static_cast<std::size_t>(n)] = std::pow(kQuadratureGoal, -0.5 / n);
  return rho;
}

std::vector<double> entire_half_widths(int n_max) {
  std::vector<double> hw(static_cast<std::size_t>(std::max(0, n_max)) + 1, 0.0);
  for (int n = 1; n <= n_max; ++n) {
    // (2 hw K)^(2n) (n!)^4 / ((2n + 1) ((2n)!)^3) <= goal
    const double log_c = 4 * std::lgamma(n + 1.0) - std::log(2.0 * n + 1) - 3 * std::lgamma(2.0 * n + 1);
    hw[static_cast<std::size_t>(n)] = std::exp((std::log(kQuadratureGoal) - log_c) / (2.0 * n)) / (2.0 * kBandwidth);
  }
  return hw;
}

static int smooth_order(const ArcFeatures& f, const double* entire_hw, const double* pole_rho, double lo, double hi,
                 int min_order, int full) {
  const double mid = 0.5 * (lo + hi), hw = 0.5 * (hi - lo);
  int n = std::min(min_order, full);
  while (n < full && hw > entire_hw[n]) ++n;
  if (n < full && f.pole) {
    // The branch point nearest the piece (its copies 2 pi apart): rho^(-2n) <= goal.
    const double re = f.pole_re + kTwoPi * round_to_integer((mid - f.pole_re) / kTwoPi);
    const double rho = ellipse_rho(re, f.pole_im, mid, hw);
    while (n < full && rho < pole_rho[n]) ++n;
  }
  return n;
}

int piece_order(const ArcFeatures& f, const double* entire_hw, const double* pole_rho, double lo, double hi,
                int min_order, int full) {
  if (!f.reducible) return full;
  for (int k = 0; k < f.n_kinks; ++k) {
    if (inside(f.kink[k], lo, hi)) return full;
  }
  return smooth_order(f, entire_hw, pole_rho, lo, hi, min_order, full);
}

bool split_order(const ArcFeatures& f, const double* entire_hw, const double* pole_rho, double lo, double hi,
                 int min_order, int full, int& k, double& m, int& n_lo, int& n_hi) {
  if (!f.reducible) return false;
  k = -1;
  for (int j = 0; j < f.n_kinks; ++j) {
    if (!inside(f.kink[j], lo, hi)) continue;
    if (j >= f.n_normal_kinks || k >= 0) return false;  // another kink, or both normal ones (wider than pi)
    k = j;
  }
  if (k < 0) return false;
  m = std::floor((lo - f.kink[k]) / kTwoPi + 1.0);  // as in inside(): the copy strictly inside
  const double cut = f.kink[k] + kTwoPi * m;
  n_lo = smooth_order(f, entire_hw, pole_rho, lo, cut, min_order, full);
  n_hi = smooth_order(f, entire_hw, pole_rho, cut, hi, min_order, full);
  return true;
}

}  // namespace drft::detail
