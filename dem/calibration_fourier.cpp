// Linear least squares of the Li 2013 Fourier form to a measured alpha0 table
// (calibration.hpp): design matrix, QR solve, covariance, R^2, residuals.
#include <cmath>

#include <Eigen/Dense>

#include "drft/common/error.hpp"
#include "drft/dem/calibration.hpp"

namespace drft::dem::calib {

namespace {

// A basis term: letter (A/B for z, C/D for x), m, n. A/C multiply cos(2 m beta + n gamma),
// B/D multiply sin(2 m beta + n gamma).
struct Basis {
  char letter;
  int m, n;
};

double basis_value(const Basis& b, double beta, double gamma) {
  const double phase = 2.0 * b.m * beta + b.n * gamma;
  return (b.letter == 'A' || b.letter == 'C') ? std::cos(phase) : std::sin(phase);
}

std::vector<Basis> z_basis(bool full) {
  if (!full) return {{'A', 0, 0}, {'A', 1, 0}, {'B', 1, 1}, {'B', 0, 1}, {'B', -1, 1}};
  return {{'A', 0, 0}, {'A', 1, 0}, {'B', 1, 0}, {'A', 0, 1}, {'B', 0, 1},
          {'A', 1, 1}, {'B', 1, 1}, {'A', -1, 1}, {'B', -1, 1}};
}

std::vector<Basis> x_basis(bool full) {
  if (!full) return {{'C', 1, 1}, {'C', 0, 1}, {'C', -1, 1}, {'D', 1, 0}};
  return {{'C', 0, 0}, {'C', 1, 0}, {'D', 1, 0}, {'C', 0, 1}, {'D', 0, 1},
          {'C', 1, 1}, {'D', 1, 1}, {'C', -1, 1}, {'D', -1, 1}};
}

std::string term_name(const Basis& b) { return std::string(1, b.letter) + std::to_string(b.m) + std::to_string(b.n); }

struct Solved {
  Eigen::VectorXd coef;
  Eigen::MatrixXd cov;
  Eigen::VectorXd residual;
  double r2 = 0.0, rms = 0.0;
};

Solved solve(const std::vector<Basis>& basis, const std::vector<AlphaPoint>& pts, bool z) {
  const auto n = static_cast<Eigen::Index>(pts.size());
  const auto p = static_cast<Eigen::Index>(basis.size());
  Eigen::MatrixXd X(n, p);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const AlphaPoint& a = pts[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < p; ++j) X(i, j) = basis_value(basis[static_cast<std::size_t>(j)], a.beta_rad, a.gamma_rad);
    y(i) = z ? a.alpha0_z : a.alpha0_x;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  qr.setThreshold(1e-10);
  if (qr.rank() < p) {
    throw NumericsError("Fourier fit: the (beta, gamma) grid does not determine the " + std::to_string(p) +
                        " terms of the " + (z ? "alpha_z" : "alpha_x") + " fit (rank " + std::to_string(qr.rank()) +
                        "); use more distinct angles or the generic set");
  }
  Solved s;
  s.coef = qr.solve(y);
  s.residual = y - X * s.coef;
  const double rss = s.residual.squaredNorm();
  const double mean = y.mean();
  const double sst = (y.array() - mean).square().sum();
  s.r2 = sst > 0.0 ? 1.0 - rss / sst : 1.0;
  s.rms = std::sqrt(rss / static_cast<double>(n));
  const double s2 = n > p ? rss / static_cast<double>(n - p) : 0.0;
  s.cov = s2 * (X.transpose() * X).inverse();
  return s;
}

}  // namespace

FourierFit fit_fourier(const std::vector<AlphaPoint>& points, bool full) {
  FourierFit f;
  f.full = full;
  f.points = static_cast<int>(points.size());
  const std::vector<Basis> bz = z_basis(full), bx = x_basis(full);
  const Solved sz = solve(bz, points, true);
  const Solved sx = solve(bx, points, false);
  // zeta0 = alpha0_z(0, pi/2) = w . c with w the basis at (0, pi/2).
  Eigen::VectorXd w(static_cast<Eigen::Index>(bz.size()));
  for (std::size_t j = 0; j < bz.size(); ++j) w(static_cast<Eigen::Index>(j)) = basis_value(bz[j], 0.0, M_PI / 2);
  const double zeta = w.dot(sz.coef);
  f.zeta0_kgpm3 = zeta;
  f.zeta0_se_kgpm3 = std::sqrt(std::max(0.0, w.dot(sz.cov * w)));
  // Normalised c_i / zeta: gradient d(c_i/zeta)/dc = e_i / zeta - c_i w / zeta^2 (delta method).
  // The z and x fits are independent, so an x coefficient's normalised error combines its own
  // variance with zeta's.
  auto make_terms = [&](const std::vector<Basis>& basis, const Solved& s, bool is_z) {
    std::vector<FourierTerm> out;
    for (std::size_t j = 0; j < basis.size(); ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      FourierTerm t;
      t.name = term_name(basis[j]);
      t.letter = basis[j].letter;
      t.m = basis[j].m;
      t.n = basis[j].n;
      t.value_kgpm3 = s.coef(jj);
      t.se_kgpm3 = std::sqrt(std::max(0.0, s.cov(jj, jj)));
      t.normalised = zeta != 0.0 ? t.value_kgpm3 / zeta : 0.0;
      if (zeta != 0.0) {
        double var = 0.0;
        if (is_z) {
          Eigen::VectorXd g = -t.value_kgpm3 / (zeta * zeta) * w;
          g(jj) += 1.0 / zeta;
          var = g.dot(sz.cov * g);
        } else {
          const double rel_c = s.cov(jj, jj) / (zeta * zeta);
          const double rel_z = t.value_kgpm3 * t.value_kgpm3 * w.dot(sz.cov * w) / std::pow(zeta, 4);
          var = rel_c + rel_z;
        }
        t.normalised_se = std::sqrt(std::max(0.0, var));
      }
      out.push_back(t);
    }
    return out;
  };
  f.z_terms = make_terms(bz, sz, true);
  f.x_terms = make_terms(bx, sx, false);
  f.r2_z = sz.r2;
  f.r2_x = sx.r2;
  f.rms_z_kgpm3 = sz.rms;
  f.rms_x_kgpm3 = sx.rms;
  f.residual_z.assign(sz.residual.data(), sz.residual.data() + sz.residual.size());
  f.residual_x.assign(sx.residual.data(), sx.residual.data() + sx.residual.size());
  return f;
}

AlphaValue eval_fourier(const FourierFit& fit, double beta, double gamma) {
  AlphaValue v;
  for (const auto& t : fit.z_terms) v.z += t.value_kgpm3 * basis_value({t.letter, t.m, t.n}, beta, gamma);
  for (const auto& t : fit.x_terms) v.x += t.value_kgpm3 * basis_value({t.letter, t.m, t.n}, beta, gamma);
  return v;
}

}  // namespace drft::dem::calib
