// Calibration fits (design §7.3): DEM plate intrusions -> alpha(beta, gamma),
// the Li 2013 Fourier form, and lambda. Pure math on numbers; no DEM runs here.
//
// Units (docs/physics.md D7, 7.2): forces per unit length of plate F/L [N/m] per
// metre of out-of-plane thickness (or per monolayer treated as unit thickness
// for sphere-mass beds), depths [m], alpha = d(F/L)/d(depth) [N/m^3],
// alpha0 = alpha / g [kg/m^3].
//
// Sign convention (design §1.2, Li frame for motion toward +x, z down):
// the grains' force on the plate is F = (fx, fz) in the world frame; the RFT
// traction is t_x = -alpha_x depth, t_z = -alpha_z depth, so
//   alpha_x = -d(fx/L)/d(depth),   alpha_z = -d(fz/L)/d(depth)
// and a horizontal plate pushed down has alpha_z(0, 90 deg) > 0.
//
// Only drft_common is used (the DEM never depends on the solver); the tool maps
// the fitted terms onto drft::FourierCoefficients (same (letter, m, n) names).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "drft/dem/intrusion.hpp"

namespace drft::dem::calib {

// ---------------------------------------------------------------------------
// Straight-line fits with serial correlation
// ---------------------------------------------------------------------------

// Ordinary least squares y = intercept + slope x. Standard errors use the
// residual variance and are inflated for lag-1 autocorrelation r1 of the
// residuals (window-averaged force samples are correlated):
//   n_eff = n (1 - r1) / (1 + r1),  r1 clamped to [0, 0.95],  SE *= sqrt((n - 2) / (n_eff - 2)).
struct LineFit {
  double slope = 0.0, intercept = 0.0;
  double slope_se = 0.0, intercept_se = 0.0;
  double r2 = 0.0;            // coefficient of determination
  double residual_rms = 0.0;  // sqrt(RSS / n)
  double lag1 = 0.0;          // lag-1 autocorrelation of the residuals (clamped)
  double n_eff = 0.0;
  int n = 0;
  bool valid = false;         // n >= 3 and x not constant
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// Mean with a standard error corrected for lag-1 autocorrelation (same rule).
struct MeanFit {
  double mean = 0.0, se = 0.0, lag1 = 0.0, n_eff = 0.0;
  int n = 0;
  bool valid = false;  // n >= 2
};
MeanFit fit_mean(const std::vector<double>& y);

// ---------------------------------------------------------------------------
// One plate run -> alpha_x, alpha_z
// ---------------------------------------------------------------------------

// Which samples form the "linear range" of a plate run.
struct PlateWindow {
  double depth_lo_m = 0.0;     // centre depth >= this (plate fully submerged + ~2 grain diameters)
  double depth_hi_m = 1e9;     // centre depth <= this
  double skip_travel_m = 0.0;  // ignore the first part of the path (start-up transient)
  double start_depth_m = 0.0;  // centre depth at t = 0 (travel = |depth - start| / |sin gamma| or path time)
  double speed_mps = 0.0;      // drive speed (travel = speed * t)
};

struct PlateAlpha {
  double alpha_x_npm3 = 0.0, alpha_z_npm3 = 0.0;  // stress per depth [N/m^3]
  double se_x_npm3 = 0.0, se_z_npm3 = 0.0;
  // Horizontal motion (constant depth): alpha = -<F/L> / depth (through the origin);
  // otherwise the slope of F/L against depth with a free intercept.
  bool constant_depth = false;
  LineFit fx, fz;        // slope fits (constant_depth == false)
  MeanFit mx, mz;        // mean force per length (constant_depth == true)
  double mean_depth_m = 0.0;
  double depth_lo_m = 0.0, depth_hi_m = 0.0;  // depth range of the samples used
  int samples = 0;
  bool valid = false;
};
// `length_m` is the plate length L; `constant_depth` selects the estimator.
PlateAlpha fit_plate_alpha(const std::vector<IntrusionSample>& samples, double length_m, const PlateWindow& window,
                           bool constant_depth);

// Inertial number I = gamma_dot d / sqrt(P / rho_s) with gamma_dot = v / L and
// P = phi rho_s g z (so P / rho_s = phi g z; the grain density cancels).
double inertial_number(double speed_mps, double length_m, double grain_diameter_m, double packing_fraction,
                       double gravity_mps2, double depth_m);

// ---------------------------------------------------------------------------
// Fourier fit of alpha0(beta, gamma) (Li 2013 form, design §1.3)
// ---------------------------------------------------------------------------

struct AlphaPoint {
  double beta_rad = 0.0, gamma_rad = 0.0;
  double alpha0_x = 0.0, alpha0_z = 0.0;  // [kg/m^3]
};

// One fitted coefficient: name ("A00", "B-11", ...), value in kg/m^3 (absolute,
// i.e. zeta0 times the normalised coefficient), its standard error, and the
// normalised value c / zeta0 with its delta-method standard error.
struct FourierTerm {
  std::string name;
  char letter = 'A';
  int m = 0, n = 0;
  double value_kgpm3 = 0.0, se_kgpm3 = 0.0;
  double normalised = 0.0, normalised_se = 0.0;
};

struct FourierFit {
  bool full = false;              // false: the nine generic terms; true: the 9 + 9 independent terms
  std::vector<FourierTerm> z_terms, x_terms;
  double zeta0_kgpm3 = 0.0;       // fitted alpha0_z(0, 90 deg)
  double zeta0_se_kgpm3 = 0.0;
  double r2_z = 0.0, r2_x = 0.0;
  double rms_z_kgpm3 = 0.0, rms_x_kgpm3 = 0.0;  // residual RMS
  std::vector<double> residual_z, residual_x;   // measured - fitted, per input point
  int points = 0;
};

// The independent basis functions. Generic: z {A00 1, A10 cos2b, B11 sin(2b+g), B01 sin g,
// B-11 sin(g-2b)}, x {C11 cos(2b+g), C01 cos g, C-11 cos(g-2b), D10 sin 2b}. Full: per
// component {00, 10 (cos and sin of 2b), 01, 11, -11 (cos and sin)}, i.e. 9 each; the
// m = -1, n = 0 terms duplicate m = 1, n = 0 and B00/D00 vanish, so they are not fitted.
// Throws NumericsError when the design is rank deficient (too few distinct angles).
FourierFit fit_fourier(const std::vector<AlphaPoint>& points, bool full);

// Evaluate the fitted (absolute) model at (beta, gamma) [kg/m^3].
struct AlphaValue {
  double x = 0.0, z = 0.0;
};
AlphaValue eval_fourier(const FourierFit& fit, double beta_rad, double gamma_rad);

// ---------------------------------------------------------------------------
// lambda (design §7.3 a): [F(z, v) - F_qs(z)] / L = lambda rho v^2
// ---------------------------------------------------------------------------

struct LambdaRun {
  double speed_mps = 0.0;
  double froude = 0.0;            // v / sqrt(g R) for the record
  double excess_npm2 = 0.0;       // mean of F/L - alpha z over the window [N/m^2]
  double excess_se_npm2 = 0.0;
};

struct LambdaFit {
  double lambda_rho_kgpm3 = 0.0, lambda_rho_se_kgpm3 = 0.0;  // fitted product
  double lambda = 0.0, lambda_se = 0.0;
  double r2 = 0.0;                  // of excess against rho v^2 (through the origin)
  double reduced_chi2 = 0.0;        // weighted residuals; SE scaled by sqrt() when > 1
  std::vector<double> per_run_lambda;
  bool valid = false;
};
// Weighted (1/se^2) least squares through the origin of excess on v^2.
LambdaFit fit_lambda(const std::vector<LambdaRun>& runs, double bulk_density_kgpm3);

// A speed-dependent lambda, lambda(Fr) = lambda_ref (Fr / reference_froude)^-exponent, fitted to the
// runs' own lambda_i = excess_i / (rho v_i^2) by weighted least squares of ln lambda_i on ln Fr_i
// (weights (lambda_i / se_i)^2, the delta method). Needs >= 2 distinct Froude numbers and every
// lambda_i > 0. reference_froude: the geometric mean of the runs' Fr (lambda_ref and the exponent are
// then nearly uncorrelated).
struct LambdaPowerFit {
  double lambda_ref = 0.0, lambda_ref_se = 0.0;
  double exponent = 0.0, exponent_se = 0.0;
  double reference_froude = 1.0;
  double reduced_chi2 = 0.0;         // SEs scaled by sqrt() when > 1
  bool valid = false;
  std::string reason;                // why not valid
};
LambdaPowerFit fit_lambda_power(const std::vector<LambdaRun>& runs, double bulk_density_kgpm3);

// ---------------------------------------------------------------------------
// Several independently settled beds
// ---------------------------------------------------------------------------

// One quantity measured on n beds, each value with its own fit's standard error: the plain mean,
// the standard error of that mean from the fits, sqrt(sum se_i^2) / n, and from the spread between
// the beds, sd / sqrt(n) (sd with n - 1; needs n >= 2). `se` is the larger: the fits alone do not
// see the bed-to-bed variation of the packing, and for few beds the spread is itself uncertain.
struct ReplicaMean {
  double mean = 0.0, sd = 0.0;
  double se_fits = 0.0, se_spread = 0.0, se = 0.0;
  int n = 0;
};
ReplicaMean combine_replicas(const std::vector<double>& values, const std::vector<double>& se);

}  // namespace drft::dem::calib
