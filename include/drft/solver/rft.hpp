// Granular RFT stress-per-depth models alpha(beta, gamma) (design §1).
//
// Values are GRAVITY-NORMALISED: alpha0 = alpha / g in kg/m^3 (D5, D7); the
// stress per unit depth at gravity g is alpha0 * g [N/m^3].
// Sign convention (Li 2013 frame, design §1.2): alpha_z > 0 is an upward
// force (opposing gravity), alpha_x > 0 opposes the horizontal motion.
// Angles beta, gamma in radians, both in [-pi/2, pi/2].
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace drft {

struct AlphaPair {
  double x = 0.0;  // alpha0_x [kg/m^3]
  double z = 0.0;  // alpha0_z [kg/m^3]
};

// Li 2013 Fourier form:  alpha_z = zeta0 * sum_{m=-1..1, n=0..1} [A_mn cos(2m beta + n gamma) + B_mn sin(...)]
//                        alpha_x = zeta0 * sum [C_mn cos(...) + D_mn sin(...)]
// Index of (m, n) in the arrays: (m + 1) + 3 n.
struct FourierCoefficients {
  std::array<double, 6> A{}, B{}, C{}, D{};
  static constexpr int index(int m, int n) { return (m + 1) + 3 * n; }
  // The nine "generic" coefficients of Li et al. 2013 (Table S2), normalised so
  // that alpha_z(0, pi/2) = 1 (design §1.3).
  static FourierCoefficients li2013_generic();
  // Coefficient names "A00", "A10", "A-11", ... in index order for one letter.
  static std::string name(char letter, int m, int n);
};

// Tabulated alpha0(beta, gamma) on a rectangular grid (from DEM calibration),
// interpolated with GSL (bilinear or bicubic). Immutable and thread-safe once built.
class AlphaTable {
 public:
  // beta, gamma in radians, strictly increasing, spanning [-pi/2, pi/2];
  // values row-major [i_beta * n_gamma + i_gamma], in kg/m^3.
  AlphaTable(std::vector<double> beta, std::vector<double> gamma, std::vector<double> alpha0_x,
             std::vector<double> alpha0_z, bool bicubic);
  ~AlphaTable();
  AlphaTable(const AlphaTable&) = delete;
  AlphaTable& operator=(const AlphaTable&) = delete;

  AlphaPair eval(double beta, double gamma) const;
  // The value and its partial derivatives d/dbeta, d/dgamma [kg/m^3/rad] (zero outside the table,
  // where eval clamps).
  struct Gradient {
    AlphaPair value, d_beta, d_gamma;
  };
  Gradient eval_gradient(double beta, double gamma) const;
  const std::vector<double>& beta() const { return beta_; }
  const std::vector<double>& gamma() const { return gamma_; }
  const std::vector<double>& alpha0_x() const { return ax_; }
  const std::vector<double>& alpha0_z() const { return az_; }
  bool bicubic() const { return bicubic_; }

 private:
  struct Gsl;
  std::vector<double> beta_, gamma_, ax_, az_;
  bool bicubic_;
  std::unique_ptr<Gsl> gsl_;
};

enum class AlphaKind { Fourier, Table };

// The alpha model of a medium: Fourier form with a scale zeta0, or a table.
class AlphaModel {
 public:
  static AlphaModel fourier(double zeta0_kgpm3, const FourierCoefficients& c);
  static AlphaModel table(std::shared_ptr<const AlphaTable> t);

  AlphaKind kind() const { return kind_; }
  double zeta0() const { return zeta0_; }  // [kg/m^3] Fourier prefactor (Table: alpha0_z(0, pi/2))
  const FourierCoefficients& coefficients() const { return coef_; }
  const std::shared_ptr<const AlphaTable>& table_data() const { return table_; }

  // alpha0 at (beta, gamma) [rad].
  AlphaPair eval(double beta, double gamma) const;
  // Same, from the double angle of beta and the unit direction of gamma:
  // c2b = cos 2beta, s2b = sin 2beta, cg = cos gamma (>= 0), sg = sin gamma. No trig calls
  // for the Fourier model (hot path of the force model).
  // The folded polynomial coefficients of the Fourier form (zeta0 included; see eval_unit).
  const std::array<double, 9>& poly_x() const { return poly_x_; }
  const std::array<double, 9>& poly_z() const { return poly_z_; }

  AlphaPair eval_unit(double c2b, double s2b, double cg, double sg) const {
    if (kind_ == AlphaKind::Table) return eval_table_unit(c2b, s2b, cg, sg);
    // alpha = k0 + k1 c2b + k2 s2b + cg (k3 + k4 c2b + k5 s2b) + sg (k6 + k7 c2b + k8 s2b)
    const double* kz = poly_z_.data();
    const double* kx = poly_x_.data();
    const double z = kz[0] + kz[1] * c2b + kz[2] * s2b + cg * (kz[3] + kz[4] * c2b + kz[5] * s2b) +
                     sg * (kz[6] + kz[7] * c2b + kz[8] * s2b);
    const double x = kx[0] + kx[1] * c2b + kx[2] * s2b + cg * (kx[3] + kx[4] * c2b + kx[5] * s2b) +
                     sg * (kx[6] + kx[7] * c2b + kx[8] * s2b);
    return {x, z};
  }

 private:
  AlphaPair eval_table_unit(double c2b, double s2b, double cg, double sg) const;
  void compile_polynomial();
  std::array<double, 9> poly_z_{}, poly_x_{};  // zeta0 folded in
  AlphaKind kind_ = AlphaKind::Fourier;
  double zeta0_ = 0.0;
  FourierCoefficients coef_;
  std::shared_ptr<const AlphaTable> table_;
};

// Element angles in the Li frame (design §1.2) for outward normal n and
// element velocity v, both in the z-down world frame. `s` is the mirror sign
// (+1 when the motion is toward +x). Returned as double-angle / unit-direction terms.
struct LiAngles {
  double s;         // mirror sign: world traction t_x = -s * alpha_x * depth
  double c2b, s2b;  // cos 2beta, sin 2beta
  double cg, sg;    // cos gamma, sin gamma
};
// `speed` = |v| (passed in because the caller usually has it).
inline LiAngles li_angles(double nx, double nz, double vx, double vz, double speed) {
  // Mirror so the motion is toward +x' (design §1.2). For v_x == 0 use the
  // normal's side; the generic fit is symmetric there, so either choice agrees.
  const double s = vx > 0 ? 1.0 : (vx < 0 ? -1.0 : (nx < 0 ? -1.0 : 1.0));
  LiAngles a;
  a.s = s;
  // gamma = atan2(-v'_z, v'_x), v' = (s vx, -vz): cos gamma = |vx|/|v|, sin gamma = vz/|v|.
  if (speed > 0) {
    a.cg = (vx < 0 ? -vx : vx) / speed;
    a.sg = vz / speed;
  } else {
    a.cg = 1.0;
    a.sg = 0.0;
  }
  // beta = atan2(n'_x, -n'_z), n' = (s nx, -nz): cos beta = nz, sin beta = s nx; doubled.
  a.c2b = nz * nz - nx * nx;
  a.s2b = 2.0 * s * nx * nz;
  return a;
}
inline LiAngles li_angles(double nx, double nz, double vx, double vz) {
  return li_angles(nx, nz, vx, vz, std::sqrt(vx * vx + vz * vz));
}
// beta and gamma in radians, each in [-pi/2, pi/2] (beta in (-pi/2, pi/2]).
double li_beta(const LiAngles& a);
double li_gamma(const LiAngles& a);

}  // namespace drft
