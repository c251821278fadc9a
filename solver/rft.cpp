#include "drft/solver/rft.hpp"

#include <cmath>
#include <stdexcept>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp2d.h>
#include <gsl/gsl_spline2d.h>

#include "drft/common/error.hpp"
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

LiAngles li_angles(double nx, double nz, double vx, double vz) {
  // Mirror so the motion is toward +x' (physics.md §1.2). For v_x == 0 use the
  // normal's side; the generic fit is symmetric there, so either choice agrees.
  double s = vx > 0 ? 1.0 : (vx < 0 ? -1.0 : (nx < 0 ? -1.0 : 1.0));
  const double speed = std::hypot(vx, vz);
  LiAngles a;
  a.s = s;
  // gamma = atan2(-v'_z, v'_x) with v' = (s vx, -vz): cos gamma = |vx|/|v|, sin gamma = vz/|v|.
  if (speed > 0) {
    a.cg = std::fabs(vx) / speed;
    a.sg = vz / speed;
  } else {
    a.cg = 1.0;
    a.sg = 0.0;
  }
  // beta = atan2(n'_x, -n'_z), n' = (s nx, -nz): cos beta = nz, sin beta = s nx (then doubled).
  a.c2b = nz * nz - nx * nx;
  a.s2b = 2.0 * s * nx * nz;
  return a;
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

AlphaTable::AlphaTable(std::vector<double> beta, std::vector<double> gamma, std::vector<double> alpha0_x,
                       std::vector<double> alpha0_z, bool bicubic)
    : beta_(std::move(beta)), gamma_(std::move(gamma)), ax_(std::move(alpha0_x)), az_(std::move(alpha0_z)),
      bicubic_(bicubic), gsl_(std::make_unique<Gsl>()) {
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
  gsl_spline2d_eval_e(gsl_->x, g, b, nullptr, nullptr, &vx);
  gsl_spline2d_eval_e(gsl_->z, g, b, nullptr, nullptr, &vz);
  return {vx, vz};
}

// ---------------------------------------------------------------------------
AlphaModel AlphaModel::fourier(double zeta0_kgpm3, const FourierCoefficients& c) {
  AlphaModel m;
  m.kind_ = AlphaKind::Fourier;
  m.zeta0_ = zeta0_kgpm3;
  m.coef_ = c;
  return m;
}

AlphaModel AlphaModel::table(std::shared_ptr<const AlphaTable> t) {
  AlphaModel m;
  m.kind_ = AlphaKind::Table;
  m.table_ = std::move(t);
  m.zeta0_ = m.table_->eval(0.0, kPi / 2).z;
  return m;
}

AlphaPair AlphaModel::eval_unit(double c2b, double s2b, double cg, double sg) const {
  if (kind_ == AlphaKind::Table) {
    return table_->eval(0.5 * std::atan2(s2b, c2b), std::atan2(sg, cg));
  }
  // Phases 2 m beta + n gamma for m in {-1, 0, 1}, n in {0, 1}.
  double cs[6], sn[6];
  cs[FourierCoefficients::index(-1, 0)] = c2b;
  sn[FourierCoefficients::index(-1, 0)] = -s2b;
  cs[FourierCoefficients::index(0, 0)] = 1.0;
  sn[FourierCoefficients::index(0, 0)] = 0.0;
  cs[FourierCoefficients::index(1, 0)] = c2b;
  sn[FourierCoefficients::index(1, 0)] = s2b;
  for (int m = -1; m <= 1; ++m) {
    const int i0 = FourierCoefficients::index(m, 0), i1 = FourierCoefficients::index(m, 1);
    cs[i1] = cs[i0] * cg - sn[i0] * sg;  // cos(2 m beta + gamma)
    sn[i1] = sn[i0] * cg + cs[i0] * sg;  // sin(2 m beta + gamma)
  }
  double az = 0, ax = 0;
  for (int i = 0; i < 6; ++i) {
    az += coef_.A[i] * cs[i] + coef_.B[i] * sn[i];
    ax += coef_.C[i] * cs[i] + coef_.D[i] * sn[i];
  }
  return {zeta0_ * ax, zeta0_ * az};
}

AlphaPair AlphaModel::eval(double beta, double gamma) const {
  if (kind_ == AlphaKind::Table) return table_->eval(beta, gamma);
  return eval_unit(std::cos(2 * beta), std::sin(2 * beta), std::cos(gamma), std::sin(gamma));
}

}  // namespace drft
