// DRFT force on the disc (design §2.4, design §5, design §6.4, design §6.5).
//
// Independent answers: the closed form of the slow vertical push (design §6.4) and its tabulated values,
// the polygon-error table (design §5.2), the N = 1000 polygon horizontal-drag numbers (design §6.5), symmetry
// (mirror x -> -x), a trapezoid-rule integral of the inertial term written here, and the energy law
// (every element does negative work, design §6.5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <random>
#include <vector>

#include "drft/common/units.hpp"
#include "drft/solver/force_model.hpp"
#include "../../solver/fast_trig.hpp"

namespace drft {
namespace {

// alpha_scale = 1, pi_i = 0, zeta0 = 1: the resultant is the design §6.4 / design §6.5 quantity per zeta b_w = R = 1.
ScaledMedium unit_medium(double pi_i = 0.0) {
  ScaledMedium m;
  m.alpha = AlphaModel::fourier(1.0, FourierCoefficients::li2013_generic());
  m.alpha_scale = 1.0;
  m.pi_i = pi_i;
  m.inv_inertia = 2.0;
  return m;
}

ForceModelOptions arc_sharp() {
  ForceModelOptions o;
  o.mode = IntegrationMode::Arc;
  o.v_reg = 0.0;
  return o;
}

ForceModelOptions polygon_sharp(int n) {
  ForceModelOptions o;
  o.mode = IntegrationMode::Polygon;
  o.segments = n;
  o.v_reg = 0.0;
  return o;
}

ScaledState at_depth(double d, double vx, double vz, double omega = 0.0, double phi = 0.0) {
  ScaledState s;
  s.z = d - 1.0;  // centre depth; lowest point at depth d
  s.phi = phi;
  s.vx = vx;
  s.vz = vz;
  s.omega = omega;
  return s;
}

// design §6.4 closed form (zeta b_w = R = 1).
double f_up_closed(double d) {
  const double a = 0.206 + 0.358, c = 0.169 + 0.212 + 0.055;
  const double th0 = d >= 2.0 ? kPi : std::acos(1.0 - d);
  const double tm = std::min(th0, kPi / 2);
  return (d - 1.0) * (2 * a * tm + c * std::sin(2 * tm)) +
         (2 * a * std::sin(tm) + c * (std::sin(3 * tm) / 3 + std::sin(tm)));
}

struct PushRow {
  double d, f;
};
const PushRow kPush[] = {{0.1, 0.057874}, {0.3, 0.283371}, {0.5, 0.575051}, {1.0, 1.418667},
                         {1.5, 2.304596}, {2.0, 3.190525}, {3.0, 4.962383}};

TEST(ForceModelPush, ClosedFormMatchesPhysicsTable) {
  for (const auto& row : kPush) EXPECT_NEAR(f_up_closed(row.d), row.f, 6e-7) << row.d;
  // Small-d flat-plate limit F ~ (2/3) theta0^3.
  const double d = 1e-4, th0 = std::acos(1.0 - d);
  EXPECT_NEAR(f_up_closed(d) / (2.0 / 3.0 * th0 * th0 * th0), 1.0, 1e-3);
}

TEST(ForceModelPush, ArcModeMatchesClosedForm) {
  // docs/physics.md D9: exact active arc with Gauss-Legendre quadrature, default order 16.
  ForceModelOptions opt = arc_sharp();
  opt.order = 16;
  const DrftForceModel model(unit_medium(), opt);
  std::vector<double> depths;
  for (const auto& row : kPush) depths.push_back(row.d);
  for (double d : {0.01, 0.7, 1.3, 1.99, 2.5}) depths.push_back(d);
  for (double d : depths) {
    const Resultant r = model.resultant(at_depth(d, 0.0, 1.0));
    const double f = f_up_closed(d);
    EXPECT_NEAR(-r.fz, f, 1e-9 * f) << "d = " << d;  // fz < 0 is lift
    EXPECT_NEAR(r.fx, 0.0, 1e-12 * f) << "d = " << d;
    EXPECT_NEAR(r.torque, 0.0, 1e-12 * f) << "d = " << d;
  }
}

TEST(ForceModelPush, ArcModeDefaultOrderAccuracy) {
  // The solver's default order (8) on the slow push: quadrature error well below the 1e-4 R depth
  // target. (docs/physics.md D9 names order 16 as the default; order 8 is ~2.3e-8 relative here.)
  const DrftForceModel model(unit_medium(), arc_sharp());
  for (const auto& row : kPush) {
    const double f = f_up_closed(row.d);
    EXPECT_NEAR(-model.resultant(at_depth(row.d, 0.0, 1.0)).fz, f, 1e-7 * f) << row.d;
  }
}

TEST(ForceModelPush, RateIndependentAndLinearInZeta) {
  // design §6.1: with pi_i = 0 the force does not depend on the speed; it scales with alpha_scale.
  const DrftForceModel model(unit_medium(), arc_sharp());
  ScaledMedium m2 = unit_medium();
  m2.alpha_scale = 3.0;
  const DrftForceModel model3(m2, arc_sharp());
  for (double d : {0.2, 1.0, 2.4}) {
    const double f1 = model.resultant(at_depth(d, 0.0, 1.0)).fz;
    EXPECT_NEAR(model.resultant(at_depth(d, 0.0, 7.0)).fz, f1, 1e-12 * std::fabs(f1));
    EXPECT_NEAR(model.resultant(at_depth(d, 0.0, 0.01)).fz, f1, 1e-12 * std::fabs(f1));
    EXPECT_NEAR(model3.resultant(at_depth(d, 0.0, 1.0)).fz, 3.0 * f1, 1e-12 * std::fabs(f1));
  }
}

TEST(ForceModelPush, PolygonErrorWithinPhysicsTable) {
  // design §5.2 (polygon vs closed form), percent, to the table's precision.
  struct Row {
    int n;
    double d, pct, tol;
  };
  const Row rows[] = {
      {20, 0.1, -11.9, 0.05}, {20, 0.5, -2.8, 0.05},   {20, 1.0, -1.6, 0.05},   {20, 2.0, -0.9, 0.05},
      {100, 0.1, -0.50, 0.005}, {100, 0.5, -0.12, 0.005}, {100, 1.0, -0.06, 0.005}, {100, 2.0, -0.04, 0.005},
  };
  for (const auto& row : rows) {
    const DrftForceModel model(unit_medium(), polygon_sharp(row.n));
    const Resultant r = model.resultant(at_depth(row.d, 0.0, 1.0));
    const double f = f_up_closed(row.d);
    const double pct = 100.0 * (-r.fz - f) / f;
    EXPECT_NEAR(pct, row.pct, row.tol) << "N = " << row.n << ", d = " << row.d;
    EXPECT_NEAR(r.fx, 0.0, 1e-12);
    EXPECT_NEAR(r.torque, 0.0, 1e-12);
  }
}

TEST(ForceModelPush, PolygonConvergesToArcAsOneOverNSquared) {
  const DrftForceModel arc(unit_medium(), arc_sharp());
  for (double d : {0.5, 1.0, 2.0}) {
    const double fa = -arc.resultant(at_depth(d, 0.0, 1.0)).fz;
    double prev = 0;
    for (int n : {20, 40, 80, 160}) {
      const DrftForceModel poly(unit_medium(), polygon_sharp(n));
      const double err = std::fabs(-poly.resultant(at_depth(d, 0.0, 1.0)).fz - fa);
      if (prev > 0) {
        const double ratio = err / prev;  // 1/N^2: 0.25 per doubling
        EXPECT_GT(ratio, 0.15) << "d " << d << " N " << n;
        EXPECT_LT(ratio, 0.40) << "d " << d << " N " << n;
      }
      prev = err;
    }
    EXPECT_LT(prev / fa, 2e-3) << d;
  }
}

TEST(ForceModelDrag, HorizontalDragMatchesPhysicsTable) {
  // design §6.5, v = (1, 0), omega = 0, N = 1000 polygon numbers (F_x, F_z), z down.
  struct Row {
    double d, fx, fz;
  };
  const Row rows[] = {{0.5, -0.07964, -0.13984}, {1.0, -0.27267, -0.36700}, {3.0, -1.70698, -1.50367}};
  const DrftForceModel arc(unit_medium(), arc_sharp());
  const DrftForceModel poly20(unit_medium(), polygon_sharp(20));
  for (const auto& row : rows) {
    const Resultant r = arc.resultant(at_depth(row.d, 1.0, 0.0));
    EXPECT_NEAR(r.fx, row.fx, 1e-4) << row.d;
    EXPECT_NEAR(r.fz, row.fz, 1e-4) << row.d;
    // N = 20 within a few percent (the design §5.2 tolerance band for N = 20 at these depths).
    const Resultant p = poly20.resultant(at_depth(row.d, 1.0, 0.0));
    EXPECT_NEAR(p.fx, row.fx, 0.04 * std::fabs(row.fx) + 1e-3) << row.d;
    EXPECT_NEAR(p.fz, row.fz, 0.04 * std::fabs(row.fz) + 1e-3) << row.d;
  }
  // Moving toward -x mirrors the drag.
  const Resultant m = arc.resultant(at_depth(1.0, -1.0, 0.0));
  EXPECT_NEAR(m.fx, 0.27267, 1e-4);
  EXPECT_NEAR(m.fz, -0.36700, 1e-4);
}

ScaledState random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ScaledState s;
  s.x = 5 * u(rng);
  s.z = -0.95 + 2.9 * (0.5 + 0.5 * u(rng));  // lowest-point depth in (0.05, 2.95)
  s.phi = kPi * u(rng);
  s.vx = 3 * u(rng);
  s.vz = 3 * u(rng);
  s.omega = 3 * u(rng);
  if (u(rng) > 0.7) {  // some slow states, inside the regularisation band
    s.vx *= 1e-3;
    s.vz *= 1e-3;
    s.omega *= 1e-3;
  }
  return s;
}

std::vector<ForceModelOptions> all_modes() {
  std::vector<ForceModelOptions> out;
  for (double v_reg : {0.0, 5e-3}) {
    ForceModelOptions a;
    a.mode = IntegrationMode::Arc;
    a.v_reg = v_reg;
    out.push_back(a);
    ForceModelOptions p;
    p.mode = IntegrationMode::Polygon;
    p.segments = 20;
    p.v_reg = v_reg;
    out.push_back(p);
  }
  return out;
}

TEST(ForceModelSymmetry, MirrorFlipsFxAndTorque) {
  std::mt19937 rng(11);
  for (const ForceModelOptions& opt : all_modes()) {
    const DrftForceModel model(unit_medium(0.3), opt);
    for (int i = 0; i < 300; ++i) {
      const ScaledState s = random_state(rng);
      ScaledState m = s;
      m.x = -s.x;
      m.vx = -s.vx;
      m.omega = -s.omega;
      m.phi = kPi - s.phi;  // the mirrored polygon (vertices psi -> pi - psi)
      const Resultant a = model.resultant(s), b = model.resultant(m);
      const double scale = 1e-11 * (1.0 + std::fabs(a.fx) + std::fabs(a.fz) + std::fabs(a.torque));
      EXPECT_NEAR(a.fx, -b.fx, scale) << "mode " << static_cast<int>(opt.mode) << " v_reg " << opt.v_reg;
      EXPECT_NEAR(a.fz, b.fz, scale);
      EXPECT_NEAR(a.torque, -b.torque, scale);
    }
  }
}

TEST(ForceModelSymmetry, NoForceAboveSurfaceOrWhenLeaving) {
  for (const ForceModelOptions& opt : all_modes()) {
    const DrftForceModel model(unit_medium(0.3), opt);
    // Above the surface (lowest point at or above z = 0): nothing, whatever the motion.
    for (double d : {-2.0, -0.5, -1e-9, 0.0}) {
      const Resultant r = model.resultant(at_depth(d, 1.0, 2.0, 0.5));
      EXPECT_EQ(r.fx, 0.0);
      EXPECT_EQ(r.fz, 0.0);
      EXPECT_EQ(r.torque, 0.0);
    }
    if (opt.v_reg > 0) continue;
    // Sharp model, less than half submerged, moving away from the bed so that the leading half-disc
    // (within 90 deg of the velocity) lies above the surface: every submerged element trails.
    // Submerged: psi in (asin(1 - d), pi - asin(1 - d)); leading: |psi - psi_v| < pi/2.
    for (double d : {0.1, 0.3, 0.9}) {
      for (double ang : {-90.0, -60.0, -120.0}) {
        if (d > 0.5 && ang != -90.0) continue;  // the front-lower part would lead
        const double a = deg_to_rad(ang);
        const Resultant r = model.resultant(at_depth(d, 2.0 * std::cos(a), 2.0 * std::sin(a)));
        EXPECT_EQ(r.fx, 0.0) << d << " " << ang;
        EXPECT_EQ(r.fz, 0.0) << d << " " << ang;
        EXPECT_EQ(r.torque, 0.0) << d << " " << ang;
      }
    }
  }
  // At rest in the sharp arc model: no leading element, no force.
  const DrftForceModel arc(unit_medium(0.3), arc_sharp());
  const Resultant r = arc.resultant(at_depth(0.7, 0.0, 0.0));
  EXPECT_EQ(r.fz, 0.0);
}

TEST(ForceModelInertia, VerticalPushMatchesTrapezoidIntegral) {
  // Inertial part = total(pi_i) - total(0) = -pi_i int (v.n)^2 n ds over the submerged leading arc.
  const double pi_i = 0.4, V = 2.5;
  ForceModelOptions opt = arc_sharp();
  opt.order = 16;
  const DrftForceModel with(unit_medium(pi_i), opt);
  const DrftForceModel without(unit_medium(0.0), opt);
  const DrftForceModel poly_with(unit_medium(pi_i), polygon_sharp(2000));
  const DrftForceModel poly_without(unit_medium(0.0), polygon_sharp(2000));
  for (double d : {0.2, 0.6, 1.0, 1.7, 2.5}) {
    // Submerged arc psi in (pi/2 - h, pi/2 + h), h = acos(1 - d); leading: sin psi > 0, i.e. (0, pi).
    const double h = d >= 2 ? kPi : std::acos(1.0 - d);
    const double lo = std::max(kPi / 2 - h, 0.0), hi = std::min(kPi / 2 + h, kPi);
    const int n = 200000;
    double ix = 0, iz = 0;
    for (int k = 0; k <= n; ++k) {
      const double psi = lo + (hi - lo) * k / n;
      const double w = (k == 0 || k == n) ? 0.5 : 1.0;
      const double vn = V * std::sin(psi);
      ix += w * vn * vn * std::cos(psi);
      iz += w * vn * vn * std::sin(psi);
    }
    ix *= -pi_i * (hi - lo) / n;
    iz *= -pi_i * (hi - lo) / n;
    if (d >= 1.0) {
      EXPECT_NEAR(iz, -pi_i * V * V * 4.0 / 3.0, 1e-9);  // int_0^pi sin^3 = 4/3
    }
    const ScaledState s = at_depth(d, 0.0, V);
    const Resultant a = with.resultant(s), b = without.resultant(s);
    EXPECT_NEAR(a.fz - b.fz, iz, 1e-8 * std::fabs(iz)) << d;
    EXPECT_NEAR(a.fx - b.fx, ix, 1e-10) << d;
    EXPECT_NEAR(a.torque - b.torque, 0.0, 1e-10) << d;  // purely radial: no torque (design §2.1)
    // Second discretisation: a fine polygon agrees to its O(1/N^2) error.
    const Resultant pa = poly_with.resultant(s), pb = poly_without.resultant(s);
    EXPECT_NEAR(pa.fz - pb.fz, iz, 1e-4 * std::fabs(iz)) << d;
  }
}

// Speed-dependent lambda: the inertial part is -pi_i int (u/u0)^-p (v.n)^2 n ds with u = v.n, by the
// same trapezoid rule written here, and it is exactly the constant-lambda force when p = 0.
TEST(ForceModelInertia, SpeedDependentLambdaMatchesTrapezoidIntegral) {
  const double pi_i = 0.4, p = 0.3, u0 = 2.0, V = 2.5;
  ForceModelOptions opt = arc_sharp();
  opt.order = 16;
  ScaledMedium power = unit_medium(pi_i);
  power.lambda_exponent = p;
  power.inv_lambda_reference = 1.0 / u0;
  const DrftForceModel with(power, opt);
  const DrftForceModel without(unit_medium(0.0), opt);
  for (double d : {0.2, 1.0, 2.5}) {
    const double h = d >= 2 ? kPi : std::acos(1.0 - d);
    const double lo = std::max(kPi / 2 - h, 0.0), hi = std::min(kPi / 2 + h, kPi);
    const int n = 200000;
    double iz = 0;
    for (int k = 0; k <= n; ++k) {
      const double psi = lo + (hi - lo) * k / n;
      const double w = (k == 0 || k == n) ? 0.5 : 1.0;
      const double vn = V * std::sin(psi);
      if (vn > 0) iz += w * std::pow(vn / u0, -p) * vn * vn * std::sin(psi);  // u^(2-p) -> 0 at the ends
    }
    iz *= -pi_i * (hi - lo) / n;
    const ScaledState s = at_depth(d, 0.0, V);
    const Resultant a = with.resultant(s), b = without.resultant(s);
    // The integrand has a sqrt-like (sin^(2.7)) endpoint at psi = 0, pi for d >= 1: a little looser.
    EXPECT_NEAR(a.fz - b.fz, iz, 2e-6 * std::fabs(iz)) << d;
    EXPECT_NEAR(a.torque - b.torque, 0.0, 1e-10) << d;
    // Homogeneous of degree 2 - p in the speed.
    const Resultant a2 = with.resultant(at_depth(d, 0.0, 2 * V));
    EXPECT_NEAR((a2.fz - b.fz) / (a.fz - b.fz), std::pow(2.0, 2.0 - p), 1e-12) << d;
  }
  ScaledMedium zero = unit_medium(pi_i);
  zero.lambda_exponent = 0.0;
  zero.inv_lambda_reference = 1.0 / u0;  // ignored at p = 0
  const DrftForceModel constant(unit_medium(pi_i), opt), explicit_zero(zero, opt);
  const ScaledState s = at_depth(0.7, 1.3, 2.1, 0.4, 0.2);
  const Resultant r1 = constant.resultant(s), r2 = explicit_zero.resultant(s);
  EXPECT_EQ(r1.fx, r2.fx);
  EXPECT_EQ(r1.fz, r2.fz);
  EXPECT_EQ(r1.torque, r2.torque);
}

TEST(ForceModelRegularisation, DefaultCloseToSharpAtHighSpeed) {
  // Away from rest (|v| >> v_reg) the smoothing only touches the thin band |v.n| < v_reg, of angular
  // width ~ 2 v_reg/|v|; the symmetric smoothstep makes the change second order for the exact arc.
  // Stated bound (arc): |F_reg - F_sharp| <= 1e-4 (|F| + 1) for |v| >= 0.5 = 100 v_reg.
  // Polygon mode switches whole segments, so there the change is first order in 1/N whenever a segment
  // normal falls inside the band: bounded by the load of the two boundary segments, and rare.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double pi_i = 0.3;
  for (IntegrationMode mode : {IntegrationMode::Arc, IntegrationMode::Polygon}) {
    ForceModelOptions sharp, reg;
    sharp.mode = reg.mode = mode;
    sharp.v_reg = 0.0;
    reg.v_reg = 5e-3;
    const DrftForceModel ms(unit_medium(pi_i), sharp), mr(unit_medium(pi_i), reg);
    int big = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
      ScaledState s;
      s.z = -0.9 + 2.8 * (0.5 + 0.5 * u(rng));
      s.phi = kPi * u(rng);
      const double speed = 0.5 + 4.0 * (0.5 + 0.5 * u(rng)), dir = kPi * u(rng);
      s.vx = speed * std::cos(dir);
      s.vz = speed * std::sin(dir);
      s.omega = 0.1 * u(rng);
      const Resultant a = ms.resultant(s), b = mr.resultant(s);
      const double scale = std::fabs(a.fx) + std::fabs(a.fz) + std::fabs(a.torque) + 1.0;
      const double diff = std::fabs(a.fx - b.fx) + std::fabs(a.fz - b.fz) + std::fabs(a.torque - b.torque);
      if (mode == IntegrationMode::Arc) {
        EXPECT_LE(diff, 1e-4 * scale) << "speed " << speed << " dir " << dir << " z " << s.z;
      } else {
        const double seg = 2.0 * std::sin(kPi / 20);  // side length, N = 20
        const double v_el = speed + 0.1 * 1.0;
        const double seg_load = seg * (1.1 * (s.z + 2.0) + pi_i * v_el * v_el);  // |t| ds, one side
        EXPECT_LE(diff, 2 * 3 * seg_load) << "speed " << speed << " dir " << dir << " z " << s.z;
        if (diff > 1e-4 * scale) ++big;
      }
    }
    if (mode == IntegrationMode::Polygon) {
      EXPECT_LT(big, n / 10);
    }
  }
}

TEST(ForceModelEnergy, PowerNeverPositive) {
  // P = F.v_c + torque omega = sum over elements of t . v_p <= 0 (design §6.5: RFT power per element < 0,
  // inertial power -pi_i v_n^3 <= 0).
  std::mt19937 rng(99);
  for (const ForceModelOptions& opt : all_modes()) {
    const DrftForceModel model(unit_medium(0.3), opt);
    for (int i = 0; i < 1000; ++i) {
      const ScaledState s = random_state(rng);
      const Resultant r = model.resultant(s);
      const double p = r.fx * s.vx + r.fz * s.vz + r.torque * s.omega;
      const double scale = std::fabs(r.fx * s.vx) + std::fabs(r.fz * s.vz) + std::fabs(r.torque * s.omega);
      EXPECT_LE(p, 1e-12 * scale) << "mode " << static_cast<int>(opt.mode) << " v_reg " << opt.v_reg
                                  << " z " << s.z << " phi " << s.phi << " v (" << s.vx << ", " << s.vz
                                  << ") omega " << s.omega;
    }
  }
}

// Fewer points on short arc pieces (adaptive_order) keep the quadrature converged: against 48-point
// rules on every piece, the adaptive resultant is within 1e-9 of the force scale (goal 1e-10 per piece),
// or within twice the error of the fixed 16 + 8 rules where those are less accurate (kinks of a rolling
// contact, where the adaptive choice keeps the full rules).
TEST(ForceModelGaussLegendre, AdaptiveOrderKeepsTheQuadratureError) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ForceModelOptions adaptive, full, ref;
  full.adaptive_order = false;
  ref.adaptive_order = false;
  ref.order = ref.transition_order = 48;
  const ScaledMedium med = unit_medium(0.3);
  const DrftForceModel ma(med, adaptive), mf(med, full), mr(med, ref);
  double worst = 0;
  int within = 0;
  for (int i = 0; i < 3000; ++i) {
    ScaledState s;
    s.z = std::pow(u(rng), 3) * 2.5 - 1.0 + 1e-4;  // many shallow states, as at entry
    s.phi = kPi * (2 * u(rng) - 1);
    const double speed = i % 4 == 0 ? 0.05 * u(rng) : 25 * u(rng), dir = kPi * (2 * u(rng) - 1);
    s.vx = speed * std::cos(dir);
    s.vz = speed * std::sin(dir);
    s.omega = (i % 3 == 0 ? 1.0 : 0.2) * speed * (2 * u(rng) - 1);
    const Resultant a = ma.resultant(s), f = mf.resultant(s), r = mr.resultant(s);
    const double scale = std::fabs(r.fx) + std::fabs(r.fz) + std::fabs(r.torque);
    const double ea = std::fabs(a.fx - r.fx) + std::fabs(a.fz - r.fz) + std::fabs(a.torque - r.torque);
    const double ef = std::fabs(f.fx - r.fx) + std::fabs(f.fz - r.fz) + std::fabs(f.torque - r.torque);
    EXPECT_LE(ea, std::max(1e-9 * scale, 2 * ef)) << "z " << s.z << " v (" << s.vx << ", " << s.vz << ") omega "
                                                   << s.omega;
    if (ea > 1e-9 * scale && ea > 2 * ef) {
      std::printf("  z %.17g phi %.17g v (%.17g, %.17g) omega %.17g: %.3e (fixed %.3e)\n", s.z, s.phi, s.vx, s.vz, s.omega,
                  ea / scale, ef / scale);
    }
    worst = std::max(worst, ea / std::max(scale, 1e-300));
    within += ea <= 1e-10 * scale ? 1 : 0;
  }
  std::printf("[ adaptive order ] worst relative error %.2e, %d of 3000 states within 1e-10\n", worst, within);
}

// Nodes evaluated in SIMD lanes (2, and 4 where the processor has AVX; the node positions, from the
// sine and cosine of the offsets, and the loads) against one node at a time: the same operations in the
// same order, so the same resultant bit for bit, on shallow, deep, fast, slow and spinning states, with
// and without the inertial term, the regularisation and the adaptive orders.
TEST(ForceModelGaussLegendre, NodesInLanesEqualSingleNodesBitForBit) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0;
  for (double pi_i : {0.0, 0.3}) {
    for (double v_reg : {0.0, 5e-3}) {
      for (int lanes_adaptive = 0; lanes_adaptive < 4; ++lanes_adaptive) {
        const bool adaptive = lanes_adaptive % 2 == 0;
        ForceModelOptions paired, single;
        paired.v_reg = single.v_reg = v_reg;
        paired.adaptive_order = single.adaptive_order = adaptive;
        paired.node_lanes = lanes_adaptive < 2 ? 4 : 2;
        single.node_lanes = 1;
        const DrftForceModel mp(unit_medium(pi_i), paired), ms(unit_medium(pi_i), single);
        for (int i = 0; i < 2000; ++i) {
          ScaledState s = i % 2 == 0 ? random_state(rng) : ScaledState{};
          if (i % 2 == 1) {  // as in AdaptiveOrderKeepsTheQuadratureError: many shallow states
            s.z = std::pow(u(rng), 3) * 2.5 - 1.0 + 1e-4;
            const double speed = i % 4 == 1 ? 0.05 * u(rng) : 25 * u(rng), dir = kPi * (2 * u(rng) - 1);
            s.vx = speed * std::cos(dir);
            s.vz = speed * std::sin(dir);
            s.omega = (i % 3 == 0 ? 1.0 : 0.2) * speed * (2 * u(rng) - 1);
          }
          const Resultant a = mp.resultant(s), b = ms.resultant(s);
          ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "z " << s.z << " v (" << s.vx << ", " << s.vz << ") omega "
                                                     << s.omega << ": " << a.fx - b.fx << " " << a.fz - b.fz << " "
                                                     << a.torque - b.torque;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 32000);
}

TEST(ForceModelTrig, RoundToIntegerIsNearbyintBitForBit) {
  // Ties to even, signed zeros, and the range of the node offsets and piece midpoints (and far beyond).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> xs = {0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.49999999999999994, -0.49999999999999994,
                            1e15 + 0.5, -1e15 - 0.5, 2251799813685247.5, -2251799813685247.5, 1e-300, -1e-300};
  for (int i = 0; i < 200000; ++i) xs.push_back(u(rng) * std::pow(10.0, 16.0 * std::fabs(u(rng)) - 4.0));
  for (double x : xs) {
    const double a = detail::round_to_integer(x), b = std::nearbyint(x);
    ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << x;
  }
}

TEST(ForceModelTrig, FastSincosMatchesTheLibrary) {
  // The node offsets reach |x| <= pi (a full circle near rest); tested to 4 pi, both signs.
  double worst = 0;
  for (int i = -400000; i <= 400000; ++i) {
    const double x = 4 * kPi * i / 400000.0 + 1e-7 * (i % 7);
    double s = 0, c = 0;
    detail::fast_sincos(x, s, c);
    worst = std::max({worst, std::fabs(s - std::sin(x)), std::fabs(c - std::cos(x))});
    double sm = 0, cm = 0;
    detail::fast_sincos(-x, sm, cm);
    ASSERT_EQ(sm, -s) << x;  // odd and even, bit for bit
    ASSERT_EQ(cm, c) << x;
  }
  EXPECT_LT(worst, 3e-16);
}

TEST(ForceModelGaussLegendre, RuleIntegratesPolynomialsExactly) {
  std::vector<double> x, w;
  gauss_legendre(8, x, w);
  ASSERT_EQ(x.size(), 8u);
  // An n-point rule is exact for degree 2n - 1 = 15: int_{-1}^{1} t^14 = 2/15.
  double s0 = 0, s14 = 0, s15 = 0;
  for (int i = 0; i < 8; ++i) {
    s0 += w[i];
    s14 += w[i] * std::pow(x[i], 14);
    s15 += w[i] * std::pow(x[i], 15);
  }
  EXPECT_NEAR(s0, 2.0, 1e-14);
  EXPECT_NEAR(s14, 2.0 / 15.0, 1e-14);
  EXPECT_NEAR(s15, 0.0, 1e-14);
}

}  // namespace
}  // namespace drft
