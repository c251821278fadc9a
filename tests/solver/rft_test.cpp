// RFT alpha model: Li 2013 generic fit, sign conventions, table model (design §1.2, design §1.3, design §6.5).
//
// Independent answers: the tabulated values and closed forms of design §1.3 (derived by an
// independent script), a direct trigonometric evaluation of the Fourier sum written here (second
// method), the bilinear interpolation error bound, and the design §6.5 energy bound.
#include <gtest/gtest.h>
#include <gsl/gsl_interp.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "drft/common/units.hpp"
#include "drft/solver/rft.hpp"

namespace drft {
namespace {

constexpr double kDeg = kPi / 180.0;

AlphaModel generic(double zeta = 1.0) { return AlphaModel::fourier(zeta, FourierCoefficients::li2013_generic()); }

// Second method: the Fourier sum exactly as printed in design §1.3,
// alpha = zeta sum_{m=-1..1} sum_{n=0..1} [A cos(2 pi (m beta/pi + n gamma/(2 pi))) + B sin(...)].
AlphaPair direct_sum(const FourierCoefficients& c, double zeta, double beta, double gamma) {
  AlphaPair out;
  for (int m = -1; m <= 1; ++m) {
    for (int n = 0; n <= 1; ++n) {
      const int i = FourierCoefficients::index(m, n);
      const double phase = 2.0 * kPi * (m * beta / kPi + n * gamma / (2.0 * kPi));
      out.z += c.A[i] * std::cos(phase) + c.B[i] * std::sin(phase);
      out.x += c.C[i] * std::cos(phase) + c.D[i] * std::sin(phase);
    }
  }
  out.x *= zeta;
  out.z *= zeta;
  return out;
}

struct TableRow {
  double beta_deg, gamma_deg, az, ax;
};

// design §1.3 "Reference values for unit tests" (generic, zeta = 1).
const TableRow kReference[] = {
    {0, 90, 1.0000, 0.0000},    {0, -90, -0.2500, 0.0000},  {0, 0, 0.3750, 0.1360},
    {90, 0, 0.0370, 0.3700},    {45, 0, 0.3630, 0.3410},    {-45, 0, 0.0490, 0.1650},
    {45, 90, 0.5640, 0.2190},   {-45, 90, 0.5640, -0.2190}, {90, 90, 0.1280, 0.0000},
    {45, 45, 0.5702, 0.3595},   {-45, -45, -0.1582, 0.1835},
};

TEST(RftAlpha, GenericFitMatchesPhysicsTable) {
  const AlphaModel a = generic();
  for (const auto& row : kReference) {
    const AlphaPair v = a.eval(row.beta_deg * kDeg, row.gamma_deg * kDeg);
    EXPECT_NEAR(v.z, row.az, 1e-4) << "beta " << row.beta_deg << " gamma " << row.gamma_deg;
    EXPECT_NEAR(v.x, row.ax, 1e-4) << "beta " << row.beta_deg << " gamma " << row.gamma_deg;
  }
}

TEST(RftAlpha, ZetaScalesLinearlyAndNormalises) {
  // alpha_z(0, pi/2) = zeta exactly (A00 + A10 + B11 + B01 + B-11 = 1, design §1.3).
  const AlphaModel a = generic(60000.0);
  EXPECT_NEAR(a.eval(0.0, kPi / 2).z, 60000.0, 1e-9);
  const AlphaModel one = generic();
  for (const auto& row : kReference) {
    const AlphaPair v = a.eval(row.beta_deg * kDeg, row.gamma_deg * kDeg);
    const AlphaPair w = one.eval(row.beta_deg * kDeg, row.gamma_deg * kDeg);
    EXPECT_NEAR(v.z, 60000.0 * w.z, 1e-9);
    EXPECT_NEAR(v.x, 60000.0 * w.x, 1e-9);
  }
}

TEST(RftAlpha, VerticalMotionClosedForms) {
  // design §1.3: alpha_z(beta, pi/2) = 0.564 + 0.436 cos 2 beta, alpha_x(beta, pi/2) = 0.219 sin 2 beta.
  const AlphaModel a = generic();
  for (int d = -90; d <= 90; ++d) {
    const double b = d * kDeg;
    const AlphaPair v = a.eval(b, kPi / 2);
    EXPECT_NEAR(v.z, 0.564 + 0.436 * std::cos(2 * b), 1e-12) << d;
    EXPECT_NEAR(v.x, 0.219 * std::sin(2 * b), 1e-12) << d;
    // Mirror symmetry used for v_x = 0 (design §1.2): alpha_z even, alpha_x odd in beta at gamma = +-pi/2.
    for (double g : {kPi / 2, -kPi / 2}) {
      const AlphaPair p = a.eval(b, g), m = a.eval(-b, g);
      EXPECT_NEAR(p.z, m.z, 1e-14);
      EXPECT_NEAR(p.x, -m.x, 1e-14);
    }
  }
}

TEST(RftAlpha, PiPeriodicInBeta) {
  const AlphaModel a = generic();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-kPi / 2, kPi / 2);
  for (int i = 0; i < 200; ++i) {
    const double b = u(rng), g = u(rng);
    const AlphaPair v = a.eval(b, g);
    for (double shift : {kPi, -kPi, 2 * kPi}) {
      const AlphaPair w = a.eval(b + shift, g);
      EXPECT_NEAR(v.z, w.z, 1e-13);
      EXPECT_NEAR(v.x, w.x, 1e-13);
    }
  }
}

TEST(RftAlpha, FullCoefficientSetMatchesDirectFourierSum) {
  // All 24 coefficients non-zero (the B/D m = 0, n = 0 terms multiply sin 0 = 0 in both methods).
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FourierCoefficients c;
  for (int i = 0; i < 6; ++i) {
    c.A[i] = u(rng);
    c.B[i] = u(rng);
    c.C[i] = u(rng);
    c.D[i] = u(rng);
  }
  const double zeta = 3.7;
  const AlphaModel a = AlphaModel::fourier(zeta, c);
  std::uniform_real_distribution<double> ang(-kPi / 2, kPi / 2);
  for (int i = 0; i < 500; ++i) {
    const double b = ang(rng), g = ang(rng);
    const AlphaPair v = a.eval(b, g), w = direct_sum(c, zeta, b, g);
    EXPECT_NEAR(v.z, w.z, 1e-12) << b << " " << g;
    EXPECT_NEAR(v.x, w.x, 1e-12) << b << " " << g;
  }
  // The generic set through the same second method.
  const FourierCoefficients gen = FourierCoefficients::li2013_generic();
  const AlphaModel ag = generic();
  for (int i = 0; i < 200; ++i) {
    const double b = ang(rng), g = ang(rng);
    const AlphaPair v = ag.eval(b, g), w = direct_sum(gen, 1.0, b, g);
    EXPECT_NEAR(v.z, w.z, 1e-13);
    EXPECT_NEAR(v.x, w.x, 1e-13);
  }
}

// World-frame traction per unit depth from li_angles (design §1.2 algorithm).
struct Traction {
  double tx, tz;
};
Traction traction(const AlphaModel& a, double nx, double nz, double vx, double vz) {
  const LiAngles l = li_angles(nx, nz, vx, vz);
  const AlphaPair al = a.eval_unit(l.c2b, l.s2b, l.cg, l.sg);
  return {-l.s * al.x, -al.z};
}

TEST(RftAngles, SignChecksOfPhysicsSection12) {
  const AlphaModel a = generic();
  const double r = 1.0 / std::sqrt(2.0);
  {  // Vertical plate, front face +x, moving +x: drag along -x (alpha_x(90, 0) = 0.370).
    const LiAngles l = li_angles(1, 0, 1, 0);
    EXPECT_EQ(l.s, 1.0);
    EXPECT_NEAR(li_beta(l), kPi / 2, 1e-15);
    EXPECT_NEAR(li_gamma(l), 0.0, 1e-15);
    const Traction t = traction(a, 1, 0, 1, 0);
    EXPECT_NEAR(t.tx, -0.370, 1e-12);
    EXPECT_NEAR(t.tz, -0.037, 1e-12);  // alpha_z(90, 0) = 0.037 > 0: slight lift (z down)
  }
  {  // Mirror: front face -x, moving -x: drag along +x, same lift.
    const LiAngles l = li_angles(-1, 0, -1, 0);
    EXPECT_EQ(l.s, -1.0);
    EXPECT_NEAR(li_beta(l), kPi / 2, 1e-15);
    const Traction t = traction(a, -1, 0, -1, 0);
    EXPECT_NEAR(t.tx, 0.370, 1e-12);
    EXPECT_NEAR(t.tz, -0.037, 1e-12);
  }
  {  // Horizontal plate pushed down (normal +z = down): beta 0, gamma +90, full lift 1.
    const LiAngles l = li_angles(0, 1, 0, 1);
    EXPECT_NEAR(li_beta(l), 0.0, 1e-15);
    EXPECT_NEAR(li_gamma(l), kPi / 2, 1e-15);
    const Traction t = traction(a, 0, 1, 0, 1);
    EXPECT_NEAR(t.tz, -1.0, 1e-12);
    EXPECT_NEAR(t.tx, 0.0, 1e-12);
  }
  {  // Horizontal plate pulled up (normal -z): gamma -90, alpha_z = -0.25, i.e. a small DOWNWARD force.
    const LiAngles l = li_angles(0, -1, 0, -1);
    EXPECT_NEAR(li_gamma(l), -kPi / 2, 1e-15);
    EXPECT_NEAR(std::cos(2 * li_beta(l)), 1.0, 1e-15);  // beta = 0 mod pi
    const Traction t = traction(a, 0, -1, 0, -1);
    EXPECT_NEAR(t.tz, 0.25, 1e-12);
  }
  {  // Forward-down face (outward normal (+x, +z)/sqrt2) moving +x: beta = +45, large lift 0.363.
    const LiAngles l = li_angles(r, r, 1, 0);
    EXPECT_NEAR(li_beta(l), kPi / 4, 1e-15);
    const Traction t = traction(a, r, r, 1, 0);
    EXPECT_NEAR(t.tz, -0.363, 1e-12);
    EXPECT_NEAR(t.tx, -0.341, 1e-12);
  }
  {  // Forward-up face (outward normal (+x, -z)/sqrt2) moving +x: beta = -45, little lift 0.049.
    const LiAngles l = li_angles(r, -r, 1, 0);
    EXPECT_NEAR(li_beta(l), -kPi / 4, 1e-15);
    const Traction t = traction(a, r, -r, 1, 0);
    EXPECT_NEAR(t.tz, -0.049, 1e-12);
    EXPECT_NEAR(t.tx, -0.165, 1e-12);
  }
  {  // Moving down at 45 deg toward +x: gamma = +45.
    const LiAngles l = li_angles(0, 1, 1, 1);
    EXPECT_NEAR(li_gamma(l), kPi / 4, 1e-15);
  }
}

TEST(RftAngles, MirrorSymmetryOfTraction) {
  // x -> -x maps (n, v) to ((-nx, nz), (-vx, vz)): t_x -> -t_x, t_z unchanged.
  const AlphaModel a = generic();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const double psi = u(rng) * kPi;
    const double nx = std::cos(psi), nz = std::sin(psi);
    const double vx = u(rng), vz = u(rng);
    const Traction t = traction(a, nx, nz, vx, vz), m = traction(a, -nx, nz, -vx, vz);
    EXPECT_NEAR(t.tx, -m.tx, 1e-13);
    EXPECT_NEAR(t.tz, m.tz, 1e-13);
    const LiAngles l = li_angles(nx, nz, vx, vz), lm = li_angles(-nx, nz, -vx, vz);
    EXPECT_EQ(l.s, -lm.s);
    EXPECT_NEAR(l.c2b, lm.c2b, 1e-15);
    EXPECT_NEAR(l.s2b, lm.s2b, 1e-15);
    EXPECT_NEAR(l.cg, lm.cg, 1e-15);
    EXPECT_NEAR(l.sg, lm.sg, 1e-15);
  }
  // Vertical motion: the two mirror choices for v_x = 0 agree (design §1.2).
  for (int d = -179; d < 180; d += 7) {
    const double nx = std::cos(d * kDeg), nz = std::sin(d * kDeg);
    const Traction t = traction(a, nx, nz, 0, 1), m = traction(a, -nx, nz, 0, 1);
    EXPECT_NEAR(t.tx, -m.tx, 1e-13);
    EXPECT_NEAR(t.tz, m.tz, 1e-13);
  }
}

TEST(RftTable, ReproducesFourierAtNodesAndWithinBilinearBound) {
  const AlphaModel f = generic();
  const int n = 13;  // 15 deg steps over [-90, 90]
  const double h = kPi / (n - 1);
  std::vector<double> beta(n), gamma(n), ax(n * n), az(n * n);
  for (int i = 0; i < n; ++i) beta[i] = gamma[i] = -kPi / 2 + h * i;
  beta[n - 1] = gamma[n - 1] = kPi / 2;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const AlphaPair v = f.eval(beta[i], gamma[j]);
      ax[i * n + j] = v.x;
      az[i * n + j] = v.z;
    }
  }
  auto table = std::make_shared<const AlphaTable>(beta, gamma, ax, az, false);
  const AlphaModel t = AlphaModel::table(table);
  EXPECT_NEAR(t.zeta0(), 1.0, 1e-14);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const AlphaPair v = t.eval(beta[i], gamma[j]), w = f.eval(beta[i], gamma[j]);
      EXPECT_NEAR(v.x, w.x, 1e-14) << i << "," << j;
      EXPECT_NEAR(v.z, w.z, 1e-14) << i << "," << j;
    }
  }
  // Bilinear error bound: |f - I f| <= h^2/8 (max|f_bb| + max|f_gg|). From the generic coefficients:
  // |d2 alpha_z/d beta2| <= 4 (A10 + B11 + |B-11|) = 1.744, |d2 alpha_z/d gamma2| <= B11 + B01 + B-11 = 0.625;
  // |d2 alpha_x/d beta2| <= 4 (|C11| + C-11 + D10) = 0.876, |d2 alpha_x/d gamma2| <= |C11| + C01 + C-11 = 0.384.
  const double bz = h * h / 8 * (1.744 + 0.625), bx = h * h / 8 * (0.876 + 0.384);
  double worst_z = 0;
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      for (double fb : {0.25, 0.5, 0.8}) {
        for (double fg : {0.3, 0.5}) {
          const double b = beta[i] + fb * h, g = gamma[j] + fg * h;
          const AlphaPair v = t.eval(b, g), w = f.eval(b, g);
          EXPECT_LE(std::fabs(v.z - w.z), bz) << b << " " << g;
          EXPECT_LE(std::fabs(v.x - w.x), bx) << b << " " << g;
          worst_z = std::max(worst_z, std::fabs(v.z - w.z));
        }
      }
    }
  }
  EXPECT_GT(worst_z, 1e-4);  // the table really interpolates (it is not the Fourier model in disguise)
  // The eval_unit path used by the force model gives the same answer as eval(beta, gamma).
  const AlphaPair v = t.eval(0.3, -0.7);
  const AlphaPair u = t.eval_unit(std::cos(0.6), std::sin(0.6), std::cos(-0.7), std::sin(-0.7));
  EXPECT_NEAR(v.x, u.x, 1e-14);
  EXPECT_NEAR(v.z, u.z, 1e-14);
}

// The library turns GSL's aborting error handler off itself (once), not the CLI's main: after a
// table is built, a GSL error is a returned status (this test binary never touches the handler;
// with the default handler the call below would abort the process).
TEST(RftTable, GslErrorsAreStatusesNotAborts) {
  const int n = 4;
  std::vector<double> axis = {-kPi / 2, -0.5, 0.5, kPi / 2}, values(n * n, 1.0);
  const AlphaTable table(axis, axis, values, values, false);
  EXPECT_EQ(gsl_interp_alloc(gsl_interp_linear, 1), nullptr);  // too few points: GSL_EINVAL, returned
  EXPECT_DOUBLE_EQ(table.eval(0.1, 0.2).z, 1.0);
}

TEST(RftEnergy, ElementPowerIsNegativeOnOneDegreeGrid) {
  // design §6.5: -alpha_x cos gamma - alpha_z sin gamma <= -0.054 zeta over the whole domain.
  const double zeta = 2.5;
  const AlphaModel a = generic(zeta);
  double worst = -1e300;
  for (int bd = -90; bd <= 90; ++bd) {
    for (int gd = -90; gd <= 90; ++gd) {
      const double g = gd * kDeg;
      const AlphaPair v = a.eval(bd * kDeg, g);
      const double p = -v.x * std::cos(g) - v.z * std::sin(g);
      worst = std::max(worst, p);
      EXPECT_LE(p, -0.054 * zeta) << bd << " " << gd;
    }
  }
  // The bound is tight to the quoted precision (the maximum is -0.054x, not far below).
  EXPECT_GT(worst, -0.0555 * zeta);
}

}  // namespace
}  // namespace drft
