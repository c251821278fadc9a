// Poncelet / Katsuragi-Durian plate impact through the project's CVODE wrapper (design §6.2).
//
//   m z'' = m g - k z - b z'^2 ,  k = alpha0 g w ,  b = lambda rho w   (z down, z' > 0)
//
// Independent answers: the Lambert-W closed form of the maximum depth (CB13 energy-depth recast,
// design §6.2) evaluated with GSL's W0, the §6.2 table, and the quasi-static (b -> 0) limit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_lambert.h>

#include "drft/common/error.hpp"
#include "drft/solver/cvode_integrator.hpp"

namespace drft {
namespace {

struct Plate {
  double m = 2.0;         // kg/m
  double w = 0.02;        // m
  double rho = 1500.0;    // kg/m^3
  double lambda = 1.0;
  double alpha0 = 30.0 * 1500.0;  // kg/m^3
  double g = 9.81;
  double k() const { return alpha0 * g * w; }
  double b() const { return lambda * rho * w; }
};

// z_max = a0/(kappa d1) + (d1/2) W0(X), X = [2 (v0^2 - a0)/(kappa d1^2)] exp(-2 a0/(kappa d1^2)).
double z_max_closed(const Plate& p, double v0) {
  const double d1 = p.m / p.b(), kappa = p.k() / p.m;
  const double a0 = p.g * d1 + kappa * d1 * d1 / 2;
  const double X = 2.0 * (v0 * v0 - a0) / (kappa * d1 * d1) * std::exp(-2.0 * a0 / (kappa * d1 * d1));
  return a0 / (kappa * d1) + 0.5 * d1 * gsl_sf_lambert_W0(X);
}

// z'^2(z) = (v0^2 - a0) e^{-2 z/d1} + a0 - kappa d1 z (the same recast, used as a second check).
double speed_sq_closed(const Plate& p, double v0, double z) {
  const double d1 = p.m / p.b(), kappa = p.k() / p.m;
  const double a0 = p.g * d1 + kappa * d1 * d1 / 2;
  return (v0 * v0 - a0) * std::exp(-2.0 * z / d1) + a0 - kappa * d1 * z;
}

class PlateOde : public OdeSystem {
 public:
  explicit PlateOde(const Plate& p) : p_(p) {}
  int rhs(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = p_.g - (p_.k() * y[0] + p_.b() * y[1] * y[1]) / p_.m;
    return 0;
  }
  void roots(double, const double* y, double* g) override { g[0] = y[1]; }  // z' falls through 0: max depth

 private:
  Plate p_;
};

struct MaxDepth {
  double t = 0, z = 0, v = 0;
  bool found = false;
};

MaxDepth integrate_to_max_depth(const Plate& p, double v0, bool bdf, const std::vector<double>& atol_components = {},
                                bool lean = true) {
  PlateOde ode(p);
  CvodeOptions o;
  o.bdf = bdf;
  o.rtol = 1e-11;
  o.atol = 1e-14;
  o.atol_components = atol_components;
  o.tuning.lean_vector_ops = lean;
  o.max_steps = 200000;
  CvodeIntegrator cv(ode, 2, 1, o);
  const double y0[2] = {0.0, v0};
  cv.reset(0.0, y0);
  cv.set_root_directions({-1});
  double y[2];
  MaxDepth out;
  const AdvanceResult r = cv.advance(10.0, y);
  if (r.status == AdvanceStatus::Root && r.roots.size() == 1 && r.roots[0] == -1) {
    out.found = true;
    out.t = r.t;
    out.z = y[0];
    out.v = y[1];
  }
  return out;
}

TEST(Poncelet, ClosedFormMatchesPhysicsTable) {
  gsl_set_error_handler_off();
  const Plate p;
  const double v0s[] = {0.0, 0.5, 1.0, 3.0, 7.0};
  const double zmax[] = {0.0043499, 0.0092954, 0.0151319, 0.0337482, 0.0583193};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(z_max_closed(p, v0s[i]), zmax[i], 6e-8) << "v0 = " << v0s[i];
    // At z_max the speed from the energy-depth relation vanishes.
    EXPECT_NEAR(speed_sq_closed(p, v0s[i], z_max_closed(p, v0s[i])), 0.0, 1e-10);
  }
}

TEST(Poncelet, CvodeMaxDepthMatchesLambertW) {
  gsl_set_error_handler_off();
  const Plate p;
  for (bool bdf : {true, false}) {
    for (double v0 : {0.0, 0.5, 1.0, 3.0, 7.0}) {
      const MaxDepth m = integrate_to_max_depth(p, v0, bdf);
      ASSERT_TRUE(m.found) << "v0 = " << v0 << (bdf ? " bdf" : " adams");
      const double z = z_max_closed(p, v0);
      EXPECT_NEAR(m.z, z, 1e-6 * z) << "v0 = " << v0 << (bdf ? " bdf" : " adams");
      EXPECT_NEAR(m.v, 0.0, 1e-7);
      EXPECT_GT(m.t, 0.0);
    }
  }
}

// Absolute tolerance per component (the speed's looser than the depth's, as in the impact ODE): the
// closed form still holds to the same bound.
TEST(Poncelet, PerComponentToleranceMatchesLambertW) {
  gsl_set_error_handler_off();
  const Plate p;
  for (double v0 : {0.5, 3.0, 7.0}) {
    const MaxDepth m = integrate_to_max_depth(p, v0, true, {1e-14, 1e-12});
    ASSERT_TRUE(m.found) << v0;
    const double z = z_max_closed(p, v0);
    EXPECT_NEAR(m.z, z, 1e-6 * z) << v0;
    EXPECT_NEAR(m.v, 0.0, 1e-7);
  }
}

// The error weights of the lean path (one callback) against CVODE's own (CVodeSStolerances,
// CVodeSVtolerances with the library's vector operations): the same steps and answers bit for bit.
TEST(Poncelet, ErrorWeightCallbackEqualsTheLibraryBitForBit) {
  gsl_set_error_handler_off();
  const Plate p;
  for (const std::vector<double>& atol : {std::vector<double>{}, std::vector<double>{1e-14, 1e-12}}) {
    for (double v0 : {0.5, 7.0}) {
      const MaxDepth a = integrate_to_max_depth(p, v0, true, atol, true);
      const MaxDepth b = integrate_to_max_depth(p, v0, true, atol, false);
      ASSERT_TRUE(a.found && b.found);
      EXPECT_EQ(a.t, b.t) << v0 << " " << atol.size();
      EXPECT_EQ(a.z, b.z) << v0 << " " << atol.size();
      EXPECT_EQ(a.v, b.v) << v0 << " " << atol.size();
    }
  }
}

TEST(Poncelet, PerComponentToleranceOfTheWrongLengthIsRefused) {
  const Plate p;
  PlateOde ode(p);
  CvodeOptions o;
  o.atol_components = {1e-8, 1e-8, 1e-8};
  CvodeIntegrator cv(ode, 2, 1, o);
  const double y0[2] = {0.0, 1.0};
  EXPECT_THROW(cv.reset(0.0, y0), SolverError);
}

TEST(Poncelet, QuasiStaticLimit) {
  // b -> 0: z_max = mg/k + sqrt((mg/k)^2 + m v0^2/k) (design §6.2 limits).
  gsl_set_error_handler_off();
  Plate p;
  p.lambda = 1e-6;
  for (double v0 : {0.0, 0.5, 3.0}) {
    const double s = p.m * p.g / p.k();
    const double z_qs = s + std::sqrt(s * s + p.m * v0 * v0 / p.k());
    const MaxDepth m = integrate_to_max_depth(p, v0, true);
    ASSERT_TRUE(m.found);
    EXPECT_NEAR(m.z, z_qs, 1e-5 * z_qs) << v0;
    // (The Lambert-W form itself is ill-conditioned as b -> 0: a0 ~ kappa d1^2/2 cancels.)
  }
}

TEST(Poncelet, WrapperIsReusableAcrossResets) {
  // One integrator, several re-initialisations (as at every mode switch): same answers as fresh ones.
  gsl_set_error_handler_off();
  const Plate p;
  PlateOde ode(p);
  CvodeOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-14;
  CvodeIntegrator cv(ode, 2, 1, o);
  for (double v0 : {7.0, 1.0, 3.0}) {
    const double y0[2] = {0.0, v0};
    cv.reset(0.0, y0);
    cv.set_root_directions({-1});
    double y[2];
    // Output time before the maximum: CVODE's interpolated state obeys the energy-depth relation.
    AdvanceResult r = cv.advance(1e-3, y);
    ASSERT_EQ(r.status, AdvanceStatus::Reached);
    EXPECT_NEAR(y[1] * y[1], speed_sq_closed(p, v0, y[0]), 1e-7 * v0 * v0);
    double yi[2];
    cv.interpolate(1e-3, yi);
    EXPECT_NEAR(yi[0], y[0], 1e-15);
    r = cv.advance(10.0, y);
    ASSERT_EQ(r.status, AdvanceStatus::Root);
    const double z = z_max_closed(p, v0);
    EXPECT_NEAR(y[0], z, 1e-6 * z);
  }
  EXPECT_GE(cv.stats().reinits, 2);
}

}  // namespace
}  // namespace drft
