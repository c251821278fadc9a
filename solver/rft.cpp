#include "drft/solver/rft.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp2d.h>
#include <gsl/gsl_spline2d.h>

#include "drft/common/error.hpp"
#include "drft/common/gsl_errors.hpp"
#include "drft/common/units.hpp"

namespace drft {

FourierCoefficients FourierCoefficients::li2013_generic() {
  // Li, Zhang & Goldman, Science 339:1408 (2013), Table S2, as used by
  // qishuny/3D-RFT-wheel (RFT2D/testSingleRFT.m) and andrew-boyle2962/RFT-Calculation.
  FourierCoefficients c;
  c.A[index(0, 0)] = 0.206;
  c.A[index(1, 0)] = 0.169;
  c.B[index(1, 1)] = 0.212;
  c.B[index(0, 1)] = 0.358;
  c.B[index(-1, 1)] = 0.055;
  c.C[index(1, 1)] = -0.124;
  c.C[index(0, 1)] = 0.253;
  c.C[index(-1, 1)] = 0.007;
  c.D[index(1, 0)] = 0.088;
  return c;
}

std::string FourierCoefficients::name(char letter, int m, int n) {
  return std::string(1, letter) + std::to_string(m) + std::to_string(n);
}

double li_beta(const LiAngles& a) {
  // 2 beta in (-pi, pi]  ->  beta in (-pi/2, pi/2]
  return 0.5 * std::atan2(a.s2b, a.c2b);
}

double li_gamma(const LiAngles& a) { return std::atan2(a.sg, a.cg); }

// ---------------------------------------------------------------------------
struct AlphaTable::Gsl {
  gsl_spline2d* x = nullptr;
  gsl_spline2d* z = nullptr;
  ~Gsl() {
    if (x) gsl_spline2d_free(x);
    if (z) gsl_spline2d_free(z);
  }
};

namespace {

// A GSL evaluation status other than success (a NaN angle, for example) is an error, not a value.
void check_eval(int status, double beta, double gamma) {
  if (status == GSL_SUCCESS) return;
  throw NumericsError("alpha table: GSL evaluation failed at beta = " + std::to_string(beta) +
                      " rad, gamma = " + std::to_string(gamma) + " rad: " + gsl_strerror(status));
}

}  // namespace

AlphaTable::AlphaTable(std::vector<double> beta, std::vector<double> gamma, std::vector<double> alpha0_x,
                       std::vector<double> alpha0_z, bool bicubic)
    : beta_(std::move(beta)), gamma_(std::move(gamma)), ax_(std::move(alpha0_x)), az_(std::move(alpha0_z)),
      bicubic_(bicubic), gsl_(std::make_unique<Gsl>()) {
  use_gsl_error_codes();
  const std::size_t nb = beta_.size(), ng = gamma_.size();
  const gsl_interp2d_type* type = bicubic_ ? gsl_interp2d_bicubic : gsl_interp2d_bilinear;
  const std::size_t min_size = gsl_interp2d_type_min_size(type);
  if (nb < min_size || ng < min_size) {
    throw NumericsError("alpha table: needs at least " + std::to_string(min_size) + " points per axis");
  }
  if (ax_.size() != nb * ng || az_.size() != nb * ng) {
    throw NumericsError("alpha table: value arrays must have n_beta * n_gamma entries");
  }
  // GSL stores z[j * nx + i] for x index i, y index j; our layout is [i_beta * n_gamma + i_gamma],
  // so use gamma as GSL's x axis and beta as its y axis.
  gsl_->x = gsl_spline2d_alloc(type, ng, nb);
  gsl_->z = gsl_spline2d_alloc(type, ng, nb);
  if (!gsl_->x || !gsl_->z) throw NumericsError("alpha table: GSL allocation failed");
  if (gsl_spline2d_init(gsl_->x, gamma_.data(), beta_.data(), ax_.data(), ng, nb) != GSL_SUCCESS ||
      gsl_spline2d_init(gsl_->z, gamma_.data(), beta_.data(), az_.data(), ng, nb) != GSL_SUCCESS) {
    throw NumericsError("alpha table: GSL interpolation init failed (axes must be strictly increasing)");
  }
}

AlphaTable::~AlphaTable() = default;

AlphaPair AlphaTable::eval(double beta, double gamma) const {
  // Clamp into the table (it spans [-pi/2, pi/2]; round-off may step outside).
  auto clamp = [](double v, const std::vector<double>& axis) {
    return std::min(std::max(v, axis.front()), axis.back());
  };
  const double b = clamp(beta, beta_), g = clamp(gamma, gamma_);
  double vx = 0, vz = 0;
  // Passing null accelerators keeps eval thread-safe (accelerators are mutable caches).
  check_eval(gsl_spline2d_eval_e(gsl_->x, g, b, nullptr, nullptr, &vx), beta, gamma);
  check_eval(gsl_spline2d_eval_e(gsl_->z, g, b, nullptr, nullptr, &vz), beta, gamma);
  return {vx, vz};
}

AlphaTable::Gradient AlphaTable::eval_gradient(double beta, double gamma) const {
  Gradient g;
  g.value = eval(beta, gamma);
  const double b = std::min(std::max(beta, beta_.front()), beta_.back());
  const double c = std::min(std::max(gamma, gamma_.front()), gamma_.back());
  // GSL's x axis is gamma, its y axis beta (constructor). A clamped axis has no slope.
  if (c == gamma) {
    check_eval(gsl_spline2d_eval_deriv_x_e(gsl_->x, c, b, nullptr, nullptr, &g.d_gamma.x), beta, gamma);
    check_eval(gsl_spline2d_eval_deriv_x_e(gsl_->z, c, b, nullptr, nullptr, &g.d_gamma.z), beta, gamma);
  }
  if (b == beta) {
    check_eval(gsl_spline2d_eval_deriv_y_e(gsl_->x, c, b, nullptr, nullptr, &g.d_beta.x), beta, gamma);
    check_eval(gsl_spline2d_eval_deriv_y_e(gsl_->z, c, b, nullptr, nullptr, &g.d_beta.z), beta, gamma);
  }
  return g;
}

// ---------------------------------------------------------------------------
AlphaModel AlphaModel::fourier(double zeta0_kgpm3, const FourierCoefficients& c) {
  AlphaModel m;
  m.kind_ = AlphaKind::Fourier;
  m.zeta0_ = zeta0_kgpm3;
  m.coef_ = c;
  m.compile_polynomial();
  return m;
}

AlphaModel AlphaModel::table(std::shared_ptr<const AlphaTable> t) {
  AlphaModel m;
  m.kind_ = AlphaKind::Table;
  m.table_ = std::move(t);
  m.zeta0_ = m.table_->eval(0.0, kPi / 2).z;
  return m;
}

AlphaPair AlphaModel::eval_table_unit(double c2b, double s2b, double cg, double sg) const {
  return table_->eval(0.5 * std::atan2(s2b, c2b), std::atan2(sg, cg));
}

// With C_m = cos 2m beta, S_m = sin 2m beta, each sum_m [p_m C_m + q_m S_m] equals
// p_0 + (p_-1 + p_1) cos 2beta + (q_1 - q_-1) sin 2beta; cos(2m beta + gamma) and
// sin(2m beta + gamma) expand by angle addition into the cos gamma and sin gamma parts.
void AlphaModel::compile_polynomial() {
  using F = FourierCoefficients;
  auto fold = [](const std::array<double, 6>& p, const std::array<double, 6>& q, int n, double sign_q,
                 double* out) {
    out[0] = p[F::index(0, n)];
    out[1] = p[F::index(-1, n)] + p[F::index(1, n)];
    out[2] = sign_q * (q[F::index(1, n)] - q[F::index(-1, n)]);
  };
  auto compile = [&](const std::array<double, 6>& cosc, const std::array<double, 6>& sinc, double* k) {
    fold(cosc, sinc, 0, 1.0, k);      // n = 0:   p = cos coeffs, q = sin coeffs
    fold(cosc, sinc, 1, 1.0, k + 3);  // cos gamma part: same
    fold(sinc, cosc, 1, -1.0, k + 6); // sin gamma part: p = sin coeffs, q = -cos coeffs
    for (int i = 0; i < 9; ++i) k[i] *= zeta0_;
  };
  compile(coef_.A, coef_.B, poly_z_.data());
  compile(coef_.C, coef_.D, poly_x_.data());
}

AlphaPair AlphaModel::eval(double beta, double gamma) const {
  if (kind_ == AlphaKind::Table) return table_->eval(beta, gamma);
  return eval_unit(std::cos(2 * beta), std::sin(2 * beta), std::cos(gamma), std::sin(gamma));
}

}  // namespace drft
