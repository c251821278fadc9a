// The exact Jacobian of the force model (DrftForceModel::jacobian, forward-mode differentiation)
// and its use as CVODE's Newton matrix.
//
// Independent answers: a central difference quotient of resultant() at random states (relative
// 1e-6 of each row's largest entry), the mirror image of the state (odd rows and columns change
// sign, bit for bit), and impacts solved with the difference-quotient Newton matrix.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "drft/common/units.hpp"
#include "drft/solver/force_model.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/medium.hpp"

namespace drft {
namespace {

ScaledMedium generic_medium() {
  Projectile p;
  return scale_medium(load_medium_file(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json"), p);
}

// The generic Fourier alpha sampled on a 13 x 13 grid and interpolated bicubically.
ScaledMedium table_medium() {
  ScaledMedium m = generic_medium();
  std::vector<double> b, g, ax, az;
  for (int i = 0; i <= 12; ++i) b.push_back(-kPi / 2 + kPi * i / 12);
  g = b;
  for (double bi : b) {
    for (double gj : g) {
      const AlphaPair a = m.alpha.eval(bi, gj);
      ax.push_back(a.x);
      az.push_back(a.z);
    }
  }
  m.alpha = AlphaModel::table(std::make_shared<const AlphaTable>(b, g, ax, az, true));
  return m;
}

double component(const Resultant& r, int i) { return i == 0 ? r.fx : (i == 1 ? r.fz : r.torque); }

void set_column(ScaledState& s, int j, double v) {
  double* fields[5] = {&s.z, &s.phi, &s.vx, &s.vz, &s.omega};
  *fields[j] = v;
}
double get_column(const ScaledState& s, int j) {
  const double fields[5] = {s.z, s.phi, s.vx, s.vz, s.omega};
  return fields[j];
}

// Central difference quotient of the resultant, column j. The velocity columns step relative to the
// speed: the force turns with the element velocity's direction, on the scale of the speed itself.
void central_difference(const DrftForceModel& m, const ScaledState& s, int j, double out[3]) {
  const double y = get_column(s, j);
  const double speed = std::fabs(s.vx) + std::fabs(s.vz) + std::fabs(s.omega);
  const double h = j < 2 ? 1e-6 * std::max(1.0, std::fabs(y)) : 1e-7 * std::max(std::fabs(y), speed);
  ScaledState up = s, down = s;
  set_column(up, j, y + h);
  set_column(down, j, y - h);
  const Resultant a = m.resultant(up), b = m.resultant(down);
  for (int i = 0; i < 3; ++i) out[i] = (component(a, i) - component(b, i)) / ((y + h) - (y - h));
}

// Random contact states: lowest point 0.02 to 2.5 R deep, speeds from near rest (either side of the
// smoothing speed 5e-3) to the top of the map, any spin and orientation.
std::vector<ScaledState> random_states(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> depth(0.02, 2.5), angle(-kPi, kPi), unit(0.0, 1.0);
  std::vector<ScaledState> out;
  for (int k = 0; k < n; ++k) {
    ScaledState s;
    s.z = depth(rng) - 1.0;
    s.phi = angle(rng);
    const double speed = k % 5 == 0 ? 0.0025 + 0.02 * unit(rng) : 25.0 * unit(rng);
    const double dir = angle(rng);
    s.vx = speed * std::cos(dir);
    s.vz = speed * std::sin(dir);
    s.omega = (k % 3 == 0 ? 0.05 : 5.0) * (2.0 * unit(rng) - 1.0);
    out.push_back(s);
  }
  return out;
}

struct Check {
  double worst = 0;  // largest |analytic - quotient| / largest |entry| of the row
  int rows = 0;
};

Check compare_with_quotient(const DrftForceModel& m, const std::vector<ScaledState>& states) {
  Check c;
  for (const ScaledState& s : states) {
    const ResultantJacobian jac = m.jacobian(s);
    double dq[5][3];
    for (int j = 0; j < 5; ++j) central_difference(m, s, j, dq[j]);
    for (int i = 0; i < 3; ++i) {
      double scale = 0, err = 0;
      for (int j = 0; j < 5; ++j) {
        scale = std::max(scale, std::fabs(dq[j][i]));
        err = std::max(err, std::fabs(jac.d[i][j] - dq[j][i]));
      }
      if (scale < 1e-9) continue;  // no force on this row (leaving the bed)
      if (err / scale > c.worst && err / scale > 1e-6) {
        std::printf("  row %d: z %.17g phi %.17g v (%.17g, %.17g) omega %.17g:", i, s.z, s.phi, s.vx, s.vz, s.omega);
        for (int j = 0; j < 5; ++j) std::printf(" %.6e/%.6e", jac.d[i][j], dq[j][i]);
        std::printf("\n");
      }
      c.worst = std::max(c.worst, err / scale);
      ++c.rows;
    }
  }
  return c;
}

ForceModelOptions polygon_options() {
  ForceModelOptions o;
  o.mode = IntegrationMode::Polygon;
  return o;
}

ForceModelOptions sharp_options() {
  ForceModelOptions o;
  o.v_reg = 0.0;
  return o;
}

TEST(ForceModelJacobian, ArcModeMatchesCentralDifferenceQuotient) {
  const DrftForceModel m(generic_medium(), ForceModelOptions{});
  const Check c = compare_with_quotient(m, random_states(400, 1));
  EXPECT_GT(c.rows, 1000);
  EXPECT_LT(c.worst, 1e-6);
  std::printf("[ arc ] worst relative difference %.2e over %d rows\n", c.worst, c.rows);
}

TEST(ForceModelJacobian, SharpArcModeMatchesCentralDifferenceQuotient) {
  const DrftForceModel m(generic_medium(), sharp_options());
  const Check c = compare_with_quotient(m, random_states(200, 2));
  EXPECT_GT(c.rows, 400);
  EXPECT_LT(c.worst, 1e-6);
  std::printf("[ sharp arc ] worst relative difference %.2e over %d rows\n", c.worst, c.rows);
}

TEST(ForceModelJacobian, PolygonModeMatchesCentralDifferenceQuotient) {
  const DrftForceModel m(generic_medium(), polygon_options());
  const Check c = compare_with_quotient(m, random_states(400, 3));
  EXPECT_GT(c.rows, 1000);
  EXPECT_LT(c.worst, 1e-6);
  std::printf("[ polygon ] worst relative difference %.2e over %d rows\n", c.worst, c.rows);
}

TEST(ForceModelJacobian, TabulatedAlphaMatchesCentralDifferenceQuotient) {
  const DrftForceModel m(table_medium(), ForceModelOptions{});
  const Check c = compare_with_quotient(m, random_states(200, 4));
  EXPECT_GT(c.rows, 400);
  EXPECT_LT(c.worst, 1e-6);
  std::printf("[ table ] worst relative difference %.2e over %d rows\n", c.worst, c.rows);
}

TEST(ForceModelJacobian, SpeedDependentLambdaMatchesCentralDifferenceQuotient) {
  ScaledMedium med = generic_medium();
  med.pi_i = 0.6;  // a strong inertial term, so that its slope matters in every row
  med.lambda_exponent = 0.3;
  med.inv_lambda_reference = 1.0 / 1.5;
  const DrftForceModel m(med, ForceModelOptions{});
  const Check c = compare_with_quotient(m, random_states(300, 7));
  EXPECT_GT(c.rows, 700);
  EXPECT_LT(c.worst, 1e-6);
  std::printf("[ lambda(u) ] worst relative difference %.2e over %d rows\n", c.worst, c.rows);
}

TEST(ForceModelJacobian, ValueIsTheResultant) {
  for (const ForceModelOptions& o : {ForceModelOptions{}, polygon_options()}) {
    const DrftForceModel m(generic_medium(), o);
    for (const ScaledState& s : random_states(50, 5)) {
      const Resultant r = m.resultant(s);
      const ResultantJacobian j = m.jacobian(s);
      const double scale = 1e-13 * (std::fabs(r.fx) + std::fabs(r.fz) + std::fabs(r.torque));
      EXPECT_NEAR(j.value.fx, r.fx, scale);
      EXPECT_NEAR(j.value.fz, r.fz, scale);
      EXPECT_NEAR(j.value.torque, r.torque, scale);
    }
  }
}

TEST(ForceModelJacobian, MirrorImageFlipsOddRowsAndColumns) {
  const double row_sign[3] = {-1, 1, -1}, col_sign[5] = {1, -1, -1, 1, -1};  // (z, phi, vx, vz, omega)
  for (const ForceModelOptions& o : {ForceModelOptions{}, polygon_options()}) {
    const DrftForceModel m(generic_medium(), o);
    for (ScaledState s : random_states(50, 6)) {
      ScaledState mirror = s;
      mirror.vx = -s.vx;
      mirror.phi = -s.phi;
      mirror.omega = -s.omega;
      const ResultantJacobian a = m.jacobian(s), b = m.jacobian(mirror);
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 5; ++j) EXPECT_EQ(b.d[i][j], row_sign[i] * col_sign[j] * a.d[i][j]) << i << " " << j;
      }
    }
  }
}

TEST(ForceModelJacobian, ZeroOutOfContact) {
  const DrftForceModel m(generic_medium(), ForceModelOptions{});
  ScaledState s;
  s.z = -1.5;
  s.vz = 2.0;
  const ResultantJacobian j = m.jacobian(s);
  for (const auto& row : j.d) {
    for (double v : row) EXPECT_EQ(v, 0.0);
  }
}

ImpactSpec impact_spec(bool analytic) {
  ImpactSpec s;
  s.medium = load_medium_file(std::string(DRFT_SOURCE_DIR) + "/data/media/generic_li2013.json");
  s.output.trajectory = false;
  s.solver.analytic_jacobian = analytic;
  return s;
}

TEST(ImpactJacobian, AnalyticNewtonMatrixGivesTheSameImpacts) {
  ImpactSolver analytic(impact_spec(true)), quotient(impact_spec(false));
  struct Case {
    double fr, angle;
  };
  for (const Case c : {Case{3.553, 20}, Case{3.553, 70}, Case{24.87, 20}, Case{24.87, 70}, Case{10, 45}}) {
    LaunchSpec l;
    l.froude = c.fr;
    l.angle_rad = deg_to_rad(c.angle);
    const ImpactResult a = analytic.solve(l), q = quotient.solve(l);
    EXPECT_EQ(a.outcome, q.outcome) << c.fr << " " << c.angle;
    EXPECT_NEAR(a.max_depth_over_radius, q.max_depth_over_radius, 2e-5) << c.fr << " " << c.angle;
    EXPECT_GT(a.stats.jac_evals, 0) << c.fr << " " << c.angle;
    // No difference-quotient evaluations with the analytic matrix: fewer RHS calls per Jacobian.
    EXPECT_LT(a.stats.rhs_evals - a.stats.steps, q.stats.rhs_evals - q.stats.steps) << c.fr << " " << c.angle;
  }
}

}  // namespace
}  // namespace drft
