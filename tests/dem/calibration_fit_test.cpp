// Calibration fits (include/drft/dem/calibration.hpp) against synthetic data with
// known answers: slope fit with noise, plate-run sign convention, Fourier fit
// (exact and noisy), lambda fit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "drft/common/error.hpp"
#include "drft/dem/calibration.hpp"

namespace {

using namespace drft::dem::calib;

constexpr double kPi = 3.14159265358979323846;

TEST(CalibrationSlope, RecoversKnownSlopeFromNoisyData) {
  // F/L = 2 + 5e4 z with white noise (sigma 20 N/m) on 200 depths in [5, 25] mm.
  const double slope = 5e4, intercept = 2.0, sigma = 20.0;
  int covered = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    std::mt19937_64 rng(static_cast<unsigned>(t + 1));
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<double> x, y;
    for (int i = 0; i < 200; ++i) {
      const double z = 0.005 + 0.02 * i / 199.0;
      x.push_back(z);
      y.push_back(intercept + slope * z + noise(rng));
    }
    const LineFit f = fit_line(x, y);
    ASSERT_TRUE(f.valid);
    // Independent answer: the OLS slope SE for white noise is sigma / sqrt(sum (x - xbar)^2).
    double mx = 0.0, sxx = 0.0;
    for (double v : x) mx += v / x.size();
    for (double v : x) sxx += (v - mx) * (v - mx);
    const double se_true = sigma / std::sqrt(sxx);
    EXPECT_NEAR(f.slope_se, se_true, 0.35 * se_true);
    EXPECT_NEAR(f.slope, slope, 5.0 * se_true);
    if (std::fabs(f.slope - slope) <= f.slope_se) ++covered;
  }
  // A 1-sigma interval covers the truth ~68 % of the time.
  EXPECT_GT(covered, trials * 0.55);
  EXPECT_LT(covered, trials * 0.82);
}

TEST(CalibrationSlope, CorrelatedNoiseWidensTheError) {
  // AR(1) noise with phi = 0.8: the plain OLS error would be ~3x too small.
  const double slope = 1e4;
  int covered = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    std::mt19937_64 rng(static_cast<unsigned>(1000 + t));
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<double> x, y;
    double e = 0.0;
    for (int i = 0; i < 300; ++i) {
      e = 0.8 * e + noise(rng);
      const double z = 0.01 * i / 299.0;
      x.push_back(z);
      y.push_back(slope * z + e);
    }
    const LineFit f = fit_line(x, y);
    if (std::fabs(f.slope - slope) <= 2.0 * f.slope_se) ++covered;
  }
  EXPECT_GT(covered, trials * 0.85);  // 2-sigma coverage ~95 %
}

TEST(CalibrationPlate, SignConventionOfAHorizontalPlatePushedDown) {
  // Grains push the plate up (fz < 0, z down) with |F|/L = 3e4 N/m^3 * depth: alpha_z = +3e4.
  std::vector<drft::dem::IntrusionSample> s;
  const double L = 0.016, v = 0.01;
  for (int i = 0; i < 100; ++i) {
    drft::dem::IntrusionSample q;
    q.t_s = i * 0.03;
    q.depth_m = v * q.t_s;
    q.fz_npm = -3e4 * q.depth_m * L;
    q.fx_npm = 0.5e4 * q.depth_m * L;  // pushed toward +x by the grains: alpha_x < 0
    s.push_back(q);
  }
  PlateWindow w;
  w.depth_lo_m = 0.005;
  w.depth_hi_m = 0.025;
  w.skip_travel_m = 0.002;
  w.speed_mps = v;
  const PlateAlpha a = fit_plate_alpha(s, L, w, false);
  ASSERT_TRUE(a.valid);
  EXPECT_NEAR(a.alpha_z_npm3, 3e4, 1e-6);
  EXPECT_NEAR(a.alpha_x_npm3, -0.5e4, 1e-6);
  EXPECT_GE(a.depth_lo_m, 0.005);
  EXPECT_LE(a.depth_hi_m, 0.025);
  // Horizontal run at a fixed depth: alpha = -<F/L> / depth.
  for (auto& q : s) {
    q.depth_m = 0.02;
    q.fx_npm = -1e4 * 0.02 * L;  // drag against +x motion
    q.fz_npm = -2e4 * 0.02 * L;
  }
  PlateWindow h;
  h.depth_lo_m = -1;
  h.depth_hi_m = 1;
  h.speed_mps = v;
  const PlateAlpha b = fit_plate_alpha(s, L, h, true);
  ASSERT_TRUE(b.valid);
  EXPECT_NEAR(b.alpha_x_npm3, 1e4, 1e-6);
  EXPECT_NEAR(b.alpha_z_npm3, 2e4, 1e-6);
}

TEST(CalibrationPlate, InertialNumber) {
  // I = (v/L) d / sqrt(phi g z): v 6 mm/s, L 16 mm, d 2.41 mm, phi 0.8, z 10 mm.
  EXPECT_NEAR(inertial_number(0.006, 0.016, 0.00241, 0.8, 9.81, 0.01), 0.375 * 0.00241 / std::sqrt(0.8 * 9.81 * 0.01),
              1e-15);
}

std::vector<AlphaPoint> grid_from(double zeta, const std::vector<std::pair<std::string, double>>& cz,
                                  const std::vector<std::pair<std::string, double>>& cx) {
  auto basis = [](const std::string& name, double b, double g) {
    // name = letter m n, e.g. "B-11"
    const char letter = name[0];
    const int n = name.back() - '0';
    const int m = std::stoi(name.substr(1, name.size() - 2));
    const double ph = 2.0 * m * b + n * g;
    return (letter == 'A' || letter == 'C') ? std::cos(ph) : std::sin(ph);
  };
  std::vector<AlphaPoint> pts;
  for (int i = -3; i <= 3; ++i) {
    for (int j = -3; j <= 3; ++j) {
      AlphaPoint p;
      p.beta_rad = i * kPi / 6;
      p.gamma_rad = j * kPi / 6;
      for (const auto& c : cz) p.alpha0_z += zeta * c.second * basis(c.first, p.beta_rad, p.gamma_rad);
      for (const auto& c : cx) p.alpha0_x += zeta * c.second * basis(c.first, p.beta_rad, p.gamma_rad);
      pts.push_back(p);
    }
  }
  return pts;
}

const std::vector<std::pair<std::string, double>> kLiZ = {
    {"A00", 0.206}, {"A10", 0.169}, {"B11", 0.212}, {"B01", 0.358}, {"B-11", 0.055}};
const std::vector<std::pair<std::string, double>> kLiX = {
    {"C11", -0.124}, {"C01", 0.253}, {"C-11", 0.007}, {"D10", 0.088}};

double term(const FourierFit& f, const std::string& name) {
  for (const auto& t : f.z_terms) if (t.name == name) return t.normalised;
  for (const auto& t : f.x_terms) if (t.name == name) return t.normalised;
  return NAN;
}

TEST(CalibrationFourier, RecoversLiGenericCoefficientsExactly) {
  const double zeta = 5000.0;
  const FourierFit f = fit_fourier(grid_from(zeta, kLiZ, kLiX), false);
  EXPECT_NEAR(f.zeta0_kgpm3, zeta, 1e-9 * zeta);
  for (const auto& c : kLiZ) EXPECT_NEAR(term(f, c.first), c.second, 1e-12) << c.first;
  for (const auto& c : kLiX) EXPECT_NEAR(term(f, c.first), c.second, 1e-12) << c.first;
  EXPECT_NEAR(f.r2_z, 1.0, 1e-12);
  EXPECT_NEAR(f.r2_x, 1.0, 1e-12);
  EXPECT_LT(f.zeta0_se_kgpm3, 1e-8 * zeta);
  // Reference values of design §1.3 through the fitted model.
  const AlphaValue v = eval_fourier(f, kPi / 4, 0.0);
  EXPECT_NEAR(v.z / zeta, 0.363, 5e-4);
  EXPECT_NEAR(v.x / zeta, 0.341, 5e-4);
}

TEST(CalibrationFourier, FullSetRecoversExtraTermsExactly) {
  auto z = kLiZ;
  z.push_back({"B10", 0.03});
  z.push_back({"A01", -0.02});
  z.push_back({"A11", 0.04});
  auto x = kLiX;
  x.push_back({"C00", 0.01});
  x.push_back({"D01", 0.05});
  const FourierFit f = fit_fourier(grid_from(1000.0, z, x), true);
  EXPECT_NEAR(f.zeta0_kgpm3, 1000.0 * (1.0 + 0.04 * std::cos(kPi / 2)), 1e-9);  // A01 cos(90) = 0, A11 cos(90) = 0
  for (const auto& c : z) EXPECT_NEAR(term(f, c.first), c.second, 1e-11) << c.first;
  for (const auto& c : x) EXPECT_NEAR(term(f, c.first), c.second, 1e-11) << c.first;
  EXPECT_NEAR(term(f, "A-11"), 0.0, 1e-11);
}

TEST(CalibrationFourier, NoisyTableWithinErrors) {
  const double zeta = 5000.0, sigma = 100.0;  // 2 % of zeta
  std::vector<AlphaPoint> pts = grid_from(zeta, kLiZ, kLiX);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  for (auto& p : pts) {
    p.alpha0_z += noise(rng);
    p.alpha0_x += noise(rng);
  }
  const FourierFit f = fit_fourier(pts, false);
  EXPECT_NEAR(f.zeta0_kgpm3, zeta, 4.0 * f.zeta0_se_kgpm3);
  EXPECT_GT(f.zeta0_se_kgpm3, 0.0);
  EXPECT_LT(f.zeta0_se_kgpm3, 3.0 * sigma);
  int within = 0, total = 0;
  for (const auto& t : f.z_terms) {
    for (const auto& c : kLiZ) {
      if (c.first == t.name) {
        ++total;
        if (std::fabs(t.value_kgpm3 - zeta * c.second) <= 3.0 * t.se_kgpm3) ++within;
      }
    }
  }
  for (const auto& t : f.x_terms) {
    for (const auto& c : kLiX) {
      if (c.first == t.name) {
        ++total;
        if (std::fabs(t.value_kgpm3 - zeta * c.second) <= 3.0 * t.se_kgpm3) ++within;
      }
    }
  }
  EXPECT_EQ(total, 9);
  EXPECT_GE(within, 8);
  EXPECT_NEAR(f.rms_z_kgpm3, sigma, 0.35 * sigma);
  EXPECT_EQ(f.residual_z.size(), pts.size());
}

TEST(CalibrationFourier, RankDeficientGridIsAnError) {
  std::vector<AlphaPoint> pts = grid_from(1.0, kLiZ, kLiX);
  pts.resize(3);
  EXPECT_THROW(fit_fourier(pts, false), drft::NumericsError);
}

TEST(CalibrationLambda, RecoversLambdaRhoV2) {
  // excess = lambda rho v^2 with lambda 2.5, rho 20 kg/m^3 (monolayer areal density), 3 % noise.
  std::vector<LambdaRun> runs;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (double v : {0.3, 0.9, 1.7, 3.4, 7.0}) {
    LambdaRun r;
    r.speed_mps = v;
    const double truth = 2.5 * 20.0 * v * v;
    r.excess_se_npm2 = 0.03 * truth + 0.5;
    r.excess_npm2 = truth + r.excess_se_npm2 * noise(rng);
    runs.push_back(r);
  }
  const LambdaFit f = fit_lambda(runs, 20.0);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.lambda, 2.5, 3.0 * f.lambda_se);
  EXPECT_GT(f.lambda_se, 0.0);
  EXPECT_LT(f.lambda_se, 0.2);
  EXPECT_GT(f.r2, 0.99);
}

// Synthetic constant-speed runs from a known power law lambda = 6.8 Fr^-0.3 (the 2D DEM's measured
// trend runs from 6.8 at Fr 1 to 2.6 at Fr 25), 3 % noise: the fit recovers both within 3 SE.
TEST(CalibrationLambda, PowerLawRecoveredFromSyntheticRuns) {
  const double rho = 20.0, g = 9.81, R = 0.008;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<LambdaRun> runs;
  for (double fr : {1.0, 3.0, 6.0, 12.0, 25.0}) {
    LambdaRun r;
    r.froude = fr;
    r.speed_mps = fr * std::sqrt(g * R);
    const double truth = 6.8 * std::pow(fr, -0.3) * rho * r.speed_mps * r.speed_mps;
    r.excess_se_npm2 = 0.03 * truth;
    r.excess_npm2 = truth + r.excess_se_npm2 * noise(rng);
    runs.push_back(r);
  }
  const LambdaPowerFit f = fit_lambda_power(runs, rho);
  ASSERT_TRUE(f.valid) << f.reason;
  EXPECT_NEAR(f.reference_froude, std::pow(1.0 * 3 * 6 * 12 * 25, 0.2), 1e-12);
  EXPECT_NEAR(f.exponent, 0.3, 3 * f.exponent_se);
  EXPECT_LT(f.exponent_se, 0.05);
  const double at_ref = 6.8 * std::pow(f.reference_froude, -0.3);
  EXPECT_NEAR(f.lambda_ref, at_ref, 3 * f.lambda_ref_se);
  // Without noise: exact.
  for (auto& r : runs) r.excess_npm2 = 6.8 * std::pow(r.froude, -0.3) * rho * r.speed_mps * r.speed_mps;
  const LambdaPowerFit exact = fit_lambda_power(runs, rho);
  EXPECT_NEAR(exact.exponent, 0.3, 1e-12);
  EXPECT_NEAR(exact.lambda_ref, at_ref, 1e-12 * at_ref);
  // A constant lambda gives exponent 0; a negative excess or one Froude number is refused.
  for (auto& r : runs) r.excess_npm2 = 2.5 * rho * r.speed_mps * r.speed_mps;
  EXPECT_NEAR(fit_lambda_power(runs, rho).exponent, 0.0, 1e-12);
  runs[2].excess_npm2 = -1.0;
  EXPECT_FALSE(fit_lambda_power(runs, rho).valid);
  std::vector<LambdaRun> one(2, runs[0]);
  EXPECT_FALSE(fit_lambda_power(one, rho).valid);
}

TEST(CalibrationReplicas, MeanAndBothStandardErrorsByHand) {
  const ReplicaMean m = combine_replicas({1.0, 2.0, 3.0}, {0.3, 0.4, 0.5});
  EXPECT_EQ(m.n, 3);
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.sd, 1.0);                              // sample sd of 1, 2, 3
  EXPECT_DOUBLE_EQ(m.se_spread, 1.0 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(m.se_fits, std::sqrt(0.09 + 0.16 + 0.25) / 3.0);
  EXPECT_DOUBLE_EQ(m.se, m.se_spread);                      // the larger
  const ReplicaMean quiet = combine_replicas({5.0, 5.0}, {0.2, 0.2});
  EXPECT_DOUBLE_EQ(quiet.se_spread, 0.0);
  EXPECT_DOUBLE_EQ(quiet.se, std::sqrt(0.08) / 2.0);        // beds that agree keep their fits' error
  // One bed: exactly the bed's value and error (a calibration without replicas is unchanged).
  const double v = 0.1 + 0.2, s = 1.0 / 3.0;
  const ReplicaMean one = combine_replicas({v}, {s});
  EXPECT_EQ(one.mean, v);
  EXPECT_EQ(one.se, s);
  EXPECT_TRUE(std::isnan(combine_replicas({}, {}).mean));
}

// Synthetic beds: each bed's true value is offset from the medium's (packing differs, sd 1) and its
// fit adds noise with a known standard error 0.3. The fits' error alone misses the bed-to-bed part;
// the combined error covers the truth about as often as a 3-bed t interval should.
TEST(CalibrationReplicas, SpreadBetweenBedsEntersTheError) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> bed(0.0, 1.0), fit(0.0, 0.3);
  int covered = 0, covered_fits_only = 0;
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> values, se;
    for (int k = 0; k < 3; ++k) {
      values.push_back(10.0 + bed(rng) + fit(rng));
      se.push_back(0.3);
    }
    const ReplicaMean m = combine_replicas(values, se);
    // 2 sigma with a t quantile for 2 degrees of freedom at 95 % (4.30) would be exact; 2 SE covers
    // 82 % for a t(2) variable.
    if (std::fabs(m.mean - 10.0) < 2.0 * m.se) ++covered;
    if (std::fabs(m.mean - 10.0) < 2.0 * m.se_fits) ++covered_fits_only;
  }
  EXPECT_GT(covered, 0.78 * trials);
  EXPECT_LT(covered, 0.90 * trials);
  EXPECT_LT(covered_fits_only, 0.45 * trials);  // true sd of the mean 0.60, fits' SE 0.17
}

}  // namespace
