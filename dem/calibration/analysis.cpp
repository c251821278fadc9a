#include "drft/calibration/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "drft/common/error.hpp"
#include "drft/common/metadata.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/particles.hpp"

namespace drft::calibration {

namespace {

using nlohmann::json;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// JSON cannot hold NaN/inf: write null.
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json line_json(const calib::LineFit& f) {
  return {{"slope", num(f.slope)}, {"slope_se", num(f.slope_se)}, {"intercept", num(f.intercept)},
          {"intercept_se", num(f.intercept_se)}, {"r2", num(f.r2)}, {"residual_rms", num(f.residual_rms)},
          {"lag1", num(f.lag1)}, {"n", f.n}, {"n_eff", num(f.n_eff)}};
}

json mean_json(const calib::MeanFit& f) {
  return {{"mean", num(f.mean)}, {"se", num(f.se)}, {"lag1", num(f.lag1)}, {"n", f.n}, {"n_eff", num(f.n_eff)}};
}

json fourier_json(const calib::FourierFit& f) {
  auto terms = [](const std::vector<calib::FourierTerm>& ts) {
    json j = json::object();
    for (const auto& t : ts) {
      j[t.name] = {{"value_kgpm3", num(t.value_kgpm3)}, {"se_kgpm3", num(t.se_kgpm3)},
                   {"normalised", num(t.normalised)}, {"normalised_se", num(t.normalised_se)}};
    }
    return j;
  };
  return {{"terms", f.full ? "full (9 + 9 independent terms)" : "generic (Li 2013, 5 + 4 terms)"},
          {"points", f.points},
          {"zeta0_kgpm3", num(f.zeta0_kgpm3)},
          {"zeta0_se_kgpm3", num(f.zeta0_se_kgpm3)},
          {"alpha_z", terms(f.z_terms)},
          {"alpha_x", terms(f.x_terms)},
          {"r2_z", num(f.r2_z)},
          {"r2_x", num(f.r2_x)},
          {"rms_z_kgpm3", num(f.rms_z_kgpm3)},
          {"rms_x_kgpm3", num(f.rms_x_kgpm3)},
          {"residual_z_kgpm3", f.residual_z},
          {"residual_x_kgpm3", f.residual_x}};
}

// The run of `group` at (b, g) [deg] on the main bed (replica 0) or on replica bed `replica`.
const RunAnalysis* find_run(const std::vector<RunAnalysis>& runs, const std::string& group, double b, double g,
                            int replica = 0) {
  for (const auto& r : runs) {
    if (r.run->spec.group == group && r.run->spec.replica == replica && std::fabs(r.run->spec.beta_deg - b) < 1e-9 &&
        std::fabs(r.run->spec.gamma_deg - g) < 1e-9) {
      return &r;
    }
  }
  return nullptr;
}

// The projectile convention of a medium measured on a bed of this mass model: sphere masses give
// forces per monolayer of 2D spheres, slab and disc masses forces per metre of thickness.
ProjectileConvention convention_of(const std::string& mass_model) {
  return mass_model == "sphere" ? ProjectileConvention::SphereMonolayer : ProjectileConvention::PerMetre;
}

FourierCoefficients to_coefficients(const calib::FourierFit& f) {
  FourierCoefficients c;
  auto put = [&c](const calib::FourierTerm& t) {
    const int i = FourierCoefficients::index(t.m, t.n);
    switch (t.letter) {
      case 'A': c.A[static_cast<std::size_t>(i)] = t.normalised; break;
      case 'B': c.B[static_cast<std::size_t>(i)] = t.normalised; break;
      case 'C': c.C[static_cast<std::size_t>(i)] = t.normalised; break;
      default: c.D[static_cast<std::size_t>(i)] = t.normalised; break;
    }
  };
  for (const auto& t : f.z_terms) put(t);
  for (const auto& t : f.x_terms) put(t);
  return c;
}

// A grid run's measured alpha0 [kg/m^3] at its (beta, gamma), with the fits' standard errors.
struct MeasuredPoint {
  calib::AlphaPoint p;
  double se_x = 0.0, se_z = 0.0;
};
MeasuredPoint measured_point(const RunAnalysis& a) {
  const double g = a.gravity_mps2;
  return {{deg_to_rad(a.run->spec.beta_deg), deg_to_rad(a.run->spec.gamma_deg), a.alpha.alpha_x_npm3 / g,
           a.alpha.alpha_z_npm3 / g},
          a.alpha.se_x_npm3 / g,
          a.alpha.se_z_npm3 / g};
}

// The lambda runs of bed `replica` (0: the main bed), each as its mean excess over that bed's
// quasi-static line `qs` (slope alpha fixed, with its intercept) in the fit window.
std::vector<calib::LambdaRun> bed_lambda_runs(const std::vector<RunAnalysis>& runs, const RunAnalysis& qs, int replica,
                                              double L, double froude_speed_mps) {
  std::vector<calib::LambdaRun> out;
  for (const auto& a : runs) {
    if (a.run->spec.group != "lambda" || a.run->spec.replica != replica) continue;
    std::vector<double> excess;
    const calib::PlateWindow& w = a.run->spec.window;
    for (const auto& s : a.run->samples) {
      if (w.speed_mps * s.t_s < w.skip_travel_m || s.depth_m < w.depth_lo_m || s.depth_m > w.depth_hi_m) continue;
      const double f_up = -s.fz_npm / L;  // upward force per length
      const double f_qs = -(qs.alpha.fz.intercept + qs.alpha.fz.slope * s.depth_m);
      excess.push_back(f_up - f_qs);
    }
    const calib::MeanFit m = calib::fit_mean(excess);
    if (!m.valid) continue;
    calib::LambdaRun lr;
    lr.speed_mps = a.run->spec.plate.speed_mps;
    lr.froude = lr.speed_mps / froude_speed_mps;
    lr.excess_npm2 = m.mean;
    lr.excess_se_npm2 = m.se;
    out.push_back(lr);
  }
  return out;
}

json replica_mean_json(const calib::ReplicaMean& m) {
  return {{"mean", num(m.mean)}, {"sd", num(m.sd)}, {"se_fits", num(m.se_fits)}, {"se_spread", num(m.se_spread)},
          {"beds", m.n}};
}

struct ReplicaSummary {
  json j;                               // calibration.json's `replicas`
  calib::ReplicaMean zeta0, lambda;     // over the beds
};

// Per bed (main, then the replicas): seed, packing, bulk density and zeta0 of its own generic fit;
// the mean and spreads of zeta0 and of the per-bed lambdas.
ReplicaSummary summarise_replicas(const CalibrationSpec& spec, const std::vector<RunAnalysis>& runs,
                                  const BedStats& main, const std::vector<BedStats>& replicas,
                                  const std::vector<double>& lambda_per_bed,
                                  const std::vector<double>& lambda_se_per_bed, json points) {
  std::vector<double> zeta0s, zeta0_ses;
  json beds = json::array();
  for (std::size_t k = 0; k <= replicas.size(); ++k) {
    std::vector<calib::AlphaPoint> table;
    for (const auto& a : runs) {
      if (a.run->spec.group == "grid" && a.run->spec.replica == static_cast<int>(k) && a.alpha.valid) {
        table.push_back(measured_point(a).p);
      }
    }
    const BedStats& b = k == 0 ? main : replicas[k - 1];
    json bed = {{"seed", k == 0 ? spec.bed.deposit.seed : spec.replica_seeds[k - 1]},
                {"packing_fraction", b.packing_fraction}, {"bulk_density_kgpm3", b.bulk_density_kgpm3},
                {"grid_points", table.size()}};
    try {
      const calib::FourierFit f = calib::fit_fourier(table, false);
      zeta0s.push_back(f.zeta0_kgpm3);
      zeta0_ses.push_back(f.zeta0_se_kgpm3);
      bed["zeta0_kgpm3"] = num(f.zeta0_kgpm3);
      bed["zeta0_se_kgpm3"] = num(f.zeta0_se_kgpm3);
    } catch (const NumericsError&) {
      bed["zeta0_kgpm3"] = nullptr;  // too few valid points on this bed
    }
    beds.push_back(bed);
  }
  ReplicaSummary out;
  out.zeta0 = calib::combine_replicas(zeta0s, zeta0_ses);
  out.lambda = calib::combine_replicas(lambda_per_bed, lambda_se_per_bed);
  out.j = {{"beds", beds},
           {"zeta0_kgpm3", replica_mean_json(out.zeta0)},
           {"lambda", replica_mean_json(out.lambda)},
           {"lambda_per_bed", lambda_per_bed},
           {"points", std::move(points)},
           {"method", "the grid and lambda runs repeated on independently settled beds (replicas.seeds); the table "
                      "is the mean per grid point with the larger of the fits' and the spread's standard error; zeta0 "
                      "and lambda per bed show the bed-to-bed spread (docs/calibration.md)"}};
  return out;
}

}  // namespace

BedStats bed_stats(const dem::Bed& bed) {
  BedStats s;
  s.gravity_mps2 = bed.gravity_mps2;
  s.mean_diameter_m = 2.0 * bed.grains.mean_radius();
  const double margin = 3.0 * s.mean_diameter_m;
  s.packing_fraction = dem::packing_fraction(bed, margin);
  const auto& p = bed.grains;
  const double x0 = bed.walls.left_x_m + margin, x1 = bed.walls.right_x_m - margin;
  const double z0 = bed.surface_z_m + margin, z1 = bed.walls.floor_z_m - margin;
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x_m[i] >= x0 && p.x_m[i] < x1 && p.z_m[i] >= z0 && p.z_m[i] < z1) {
      mass += p.mass_kg[i] / dem::per_metre_thickness(bed.mass_model, bed.thickness_m);  // per metre
    }
  }
  s.bulk_density_kgpm3 = (x1 > x0 && z1 > z0) ? mass / ((x1 - x0) * (z1 - z0)) : 0.0;
  s.width_m = bed.walls.width_m();
  s.depth_m = bed.walls.floor_z_m - bed.surface_z_m;
  s.grains = p.size();
  s.mass_model = dem::to_string(bed.mass_model);
  s.info = bed.info;
  return s;
}

Calibration analyse(const CalibrationSpec& spec, const std::vector<RunResult>& results, const BedStats& main,
                    const BedStats* wide, const BedStats* gbed, double wall_seconds,
                    const std::vector<BedStats>& replicas) {
  Calibration c;
  const double L = spec.plate.length_m;
  const int n_beds = 1 + static_cast<int>(replicas.size());
  double rho_beds = main.bulk_density_kgpm3;  // the medium's bulk density: the mean over the beds
  for (const auto& b : replicas) rho_beds += b.bulk_density_kgpm3;
  rho_beds /= n_beds;
  // --- per run -----------------------------------------------------------
  for (const auto& r : results) {
    RunAnalysis a;
    a.run = &r;
    const bool replica = r.spec.bed == BedKind::Replica && r.spec.replica >= 1 &&
                         static_cast<std::size_t>(r.spec.replica) <= replicas.size();
    const BedStats& b = r.spec.bed == BedKind::Wide && wide ? *wide
                        : r.spec.bed == BedKind::Gravity && gbed ? *gbed
                        : replica ? replicas[r.spec.replica - 1] : main;
    a.gravity_mps2 = b.gravity_mps2;
    a.alpha = calib::fit_plate_alpha(r.samples, L, r.spec.window, r.spec.constant_depth);
    const double zlo = r.spec.constant_depth ? a.alpha.mean_depth_m : a.alpha.depth_lo_m;
    a.inertial_max = calib::inertial_number(r.spec.plate.speed_mps, L, b.mean_diameter_m, b.packing_fraction,
                                            b.gravity_mps2, zlo);
    a.inertial_mean = calib::inertial_number(r.spec.plate.speed_mps, L, b.mean_diameter_m, b.packing_fraction,
                                             b.gravity_mps2, a.alpha.mean_depth_m);
    c.runs.push_back(a);
  }
  // --- table (the mean over the beds) and Fourier fits --------------------
  json replica_points = json::array();
  for (const auto& a : c.runs) {
    if (a.run->spec.group != "grid" || a.run->spec.replica != 0) continue;
    std::vector<double> x, z, sx, sz;
    for (int k = 0; k < n_beds; ++k) {
      const RunAnalysis* r = find_run(c.runs, "grid", a.run->spec.beta_deg, a.run->spec.gamma_deg, k);
      if (r == nullptr || !r->alpha.valid) continue;
      const MeasuredPoint m = measured_point(*r);
      x.push_back(m.p.alpha0_x);
      z.push_back(m.p.alpha0_z);
      sx.push_back(m.se_x);
      sz.push_back(m.se_z);
    }
    if (z.empty()) continue;
    const calib::ReplicaMean mx = calib::combine_replicas(x, sx), mz = calib::combine_replicas(z, sz);
    calib::AlphaPoint p = measured_point(a).p;
    p.alpha0_x = mx.mean;
    p.alpha0_z = mz.mean;
    c.table.push_back(p);
    c.table_se_x.push_back(mx.se);
    c.table_se_z.push_back(mz.se);
    if (n_beds > 1) {
      replica_points.push_back({{"beta_deg", a.run->spec.beta_deg}, {"gamma_deg", a.run->spec.gamma_deg},
                                {"beds", mz.n}, {"alpha0_z_kgpm3", z}, {"alpha0_x_kgpm3", x},
                                {"se_z_fits", num(mz.se_fits)}, {"se_z_spread", num(mz.se_spread)},
                                {"se_x_fits", num(mx.se_fits)}, {"se_x_spread", num(mx.se_spread)}});
    }
  }
  c.generic = calib::fit_fourier(c.table, false);
  if (spec.fourier_full) {
    try {
      c.full = calib::fit_fourier(c.table, true);
      c.has_full = true;
    } catch (const NumericsError&) {
      c.has_full = false;  // grid too small for the full set; reported below
    }
  }
  const RunAnalysis* qs = find_run(c.runs, "grid", 0.0, 90.0);
  c.alpha_z_0_90_npm3 = qs ? qs->alpha.alpha_z_npm3 : kNaN;
  c.alpha_z_0_90_se_npm3 = qs ? qs->alpha.se_z_npm3 : kNaN;

  // --- checks --------------------------------------------------------------
  json checks = json::object();
  {
    double worst = 0.0;
    std::string worst_id;
    int above = 0;
    for (const auto& a : c.runs) {
      if (a.run->spec.group == "lambda") continue;
      if (a.inertial_max > worst) {
        worst = a.inertial_max;
        worst_id = a.run->spec.id;
      }
      if (a.inertial_max > spec.inertial_target) ++above;
    }
    checks["inertial_number"] = {{"target", spec.inertial_target}, {"max", num(worst)}, {"max_run", worst_id},
                                 {"runs_above_target", above},
                                 {"definition", "I = (v / L) d / sqrt(phi g z) at the shallowest fitted depth"}};
  }
  auto compare = [&](const RunAnalysis* test, const RunAnalysis* ref, double expected_ratio) {
    json j;
    if (!test || !ref || !test->alpha.valid || !ref->alpha.valid) return json{{"status", "missing"}};
    const double az_t = test->alpha.alpha_z_npm3, az_r = ref->alpha.alpha_z_npm3;
    const double ax_t = test->alpha.alpha_x_npm3, ax_r = ref->alpha.alpha_x_npm3;
    const double se_z = std::hypot(test->alpha.se_z_npm3, ref->alpha.se_z_npm3 * expected_ratio);
    const double se_x = std::hypot(test->alpha.se_x_npm3, ref->alpha.se_x_npm3 * expected_ratio);
    j["alpha_z_npm3"] = {{"test", num(az_t)}, {"test_se", num(test->alpha.se_z_npm3)}, {"reference", num(az_r)},
                         {"reference_se", num(ref->alpha.se_z_npm3)}};
    j["alpha_x_npm3"] = {{"test", num(ax_t)}, {"test_se", num(test->alpha.se_x_npm3)}, {"reference", num(ax_r)},
                         {"reference_se", num(ref->alpha.se_x_npm3)}};
    j["ratio_z"] = num(az_t / az_r);
    j["ratio_z_se"] = num(std::fabs(az_t / az_r) * std::hypot(test->alpha.se_z_npm3 / az_t, ref->alpha.se_z_npm3 / az_r));
    j["expected_ratio"] = expected_ratio;
    j["difference_z_in_se"] = num((az_t - expected_ratio * az_r) / se_z);
    j["difference_x_in_se"] = num((ax_t - expected_ratio * ax_r) / se_x);
    j["inertial_number_test"] = num(test->inertial_max);
    j["inertial_number_reference"] = num(ref->inertial_max);
    return j;
  };
  if (spec.speed_check) {
    const auto& q = spec.speed_check_deg;
    json j = compare(find_run(c.runs, "speed_halving", q.first, q.second), find_run(c.runs, "grid", q.first, q.second), 1.0);
    if (j.contains("difference_z_in_se") && j["difference_z_in_se"].is_number()) {
      j["rate_independent"] = std::fabs(j["difference_z_in_se"].get<double>()) < 1.0;
      j["rule"] = "|alpha_z(v/2) - alpha_z(v)| < sqrt(se(v/2)^2 + se(v)^2)";
    }
    checks["speed_halving"] = j;
  }
  if (spec.wall_check) {
    const auto& q = spec.wall_check_deg;
    json j = compare(find_run(c.runs, "wall", q.first, q.second), find_run(c.runs, "grid", q.first, q.second), 1.0);
    j["width_factor"] = spec.wall_width_factor;
    if (wide) j["wide_bed"] = {{"width_m", wide->width_m}, {"depth_m", wide->depth_m}, {"grains", wide->grains}};
    checks["wall"] = j;
  }
  if (spec.gravity.enabled && gbed) {
    json pts = json::array();
    const double expected = gbed->gravity_mps2 / main.gravity_mps2;
    for (const auto& q : spec.gravity.points_deg) {
      json j = compare(find_run(c.runs, "gravity", q.first, q.second), find_run(c.runs, "grid", q.first, q.second),
                       expected);
      j["beta_deg"] = q.first;
      j["gamma_deg"] = q.second;
      pts.push_back(j);
    }
    checks["gravity"] = {{"gravity_mps2", gbed->gravity_mps2}, {"reference_gravity_mps2", main.gravity_mps2},
                         {"expected_ratio", expected}, {"points", pts},
                         {"packing_fraction", gbed->packing_fraction},
                         {"note", "alpha proportional to g (D5) predicts ratio_z = expected_ratio; a mismatch is a finding"}};
  }
  c.checks = checks;

  // --- lambda (the runs of every bed, each against its own bed's quasi-static line) ---
  json lam = json::object();
  std::vector<double> lambda_per_bed, lambda_se_per_bed;
  if (spec.lambda.enabled && qs && qs->alpha.valid) {
    const double R = spec.lambda.radius_m > 0.0 ? spec.lambda.radius_m : 0.5 * L;
    for (int k = 0; k < n_beds; ++k) {
      const RunAnalysis* bed_qs = find_run(c.runs, "grid", 0.0, 90.0, k);
      if (bed_qs == nullptr || !bed_qs->alpha.valid) continue;
      const std::vector<calib::LambdaRun> bed_runs =
          bed_lambda_runs(c.runs, *bed_qs, k, L, std::sqrt(main.gravity_mps2 * R));
      const double bed_rho = k == 0 ? main.bulk_density_kgpm3 : replicas[k - 1].bulk_density_kgpm3;
      const calib::LambdaFit bed_fit = calib::fit_lambda(bed_runs, bed_rho);
      if (bed_fit.valid) {
        lambda_per_bed.push_back(bed_fit.lambda);
        lambda_se_per_bed.push_back(bed_fit.lambda_se);
      }
      c.lambda_runs.insert(c.lambda_runs.end(), bed_runs.begin(), bed_runs.end());
    }
    c.lambda = calib::fit_lambda(c.lambda_runs, rho_beds);
    json runs = json::array();
    for (std::size_t i = 0; i < c.lambda_runs.size(); ++i) {
      const auto& lr = c.lambda_runs[i];
      runs.push_back({{"froude", lr.froude}, {"speed_mps", lr.speed_mps}, {"excess_npm2", num(lr.excess_npm2)},
                      {"excess_se_npm2", num(lr.excess_se_npm2)},
                      {"rho_v2_npm2", rho_beds * lr.speed_mps * lr.speed_mps},
                      {"lambda", num(c.lambda.per_run_lambda[i])}});
    }
    lam = {{"method", "design §7.3 (a): horizontal plate (beta 0, gamma 90) at constant speed; "
                      "[F(z, v) - F_qs(z)] / L = lambda rho v^2 with F_qs the quasi-static line (alpha fixed), "
                      "weighted least squares through the origin over the same depth window"},
           {"froude_radius_m", R},
           {"lambda", num(c.lambda.lambda)},
           {"lambda_se", num(c.lambda.lambda_se)},
           {"lambda_rho_kgpm3", num(c.lambda.lambda_rho_kgpm3)},
           {"r2", num(c.lambda.r2)},
           {"reduced_chi2", num(c.lambda.reduced_chi2)},
           {"runs", runs}};
  }

  // --- replicas: per-bed zeta0 and lambda, and the spreads ----------------------------
  json replica_json = nullptr;
  if (n_beds > 1) {
    const ReplicaSummary r = summarise_replicas(spec, c.runs, main, replicas, lambda_per_bed, lambda_se_per_bed,
                                                std::move(replica_points));
    replica_json = r.j;
    // The medium's uncertainty includes the spread between beds.
    c.generic.zeta0_se_kgpm3 = std::max(c.generic.zeta0_se_kgpm3, r.zeta0.se_spread);
    if (c.lambda.valid) {
      c.lambda.lambda_se = std::max(c.lambda.lambda_se, r.lambda.se_spread);
      lam["lambda_se"] = num(c.lambda.lambda_se);
    }
  }

  // --- media ------------------------------------------------------------------
  const double zeta0 = c.generic.zeta0_kgpm3;
  const double lambda_value = c.lambda.valid ? std::max(0.0, c.lambda.lambda) : 1.0;
  const double Rp = spec.projectile.radius_m;
  const ProjectileConvention convention = convention_of(main.mass_model);
  const double mp = projectile_mass(convention, Rp, spec.projectile.density_kgpm3);
  json coeffs = json::object();
  for (const auto& t : c.generic.z_terms) coeffs[t.name] = {{"value", num(t.normalised)}, {"se", num(t.normalised_se)}};
  for (const auto& t : c.generic.x_terms) coeffs[t.name] = {{"value", num(t.normalised)}, {"se", num(t.normalised_se)}};
  json prov = {
      {"generated_by", "drft calibrate (tools/cmd_calibrate.cpp, docs/calibration.md)"},
      {"calibration_name", spec.name},
      {"bed", {{"grains", main.grains}, {"width_m", main.width_m}, {"depth_m", main.depth_m},
               {"mean_diameter_m", main.mean_diameter_m}, {"packing_fraction", main.packing_fraction},
               {"mass_model", main.mass_model}, {"gravity_mps2", main.gravity_mps2},
               {"config", spec.bed_config}}},
      {"contact", spec.bed_config.value("contact", json::object())},
      {"plate", spec.resolved["plate"]},
      {"grid", spec.resolved["grid"]},
      {"zeta0_kgpm3", num(zeta0)},
      {"zeta0_se_kgpm3", num(c.generic.zeta0_se_kgpm3)},
      {"zeta0_over_rho_g", num(zeta0 / rho_beds)},
      {"alpha_z_0_90_measured_npm3", num(c.alpha_z_0_90_npm3)},
      {"alpha_z_0_90_measured_se_npm3", num(c.alpha_z_0_90_se_npm3)},
      {"coefficients_with_se", coeffs},
      {"fit", {{"r2_z", num(c.generic.r2_z)}, {"r2_x", num(c.generic.r2_x)},
               {"rms_z_kgpm3", num(c.generic.rms_z_kgpm3)}, {"rms_x_kgpm3", num(c.generic.rms_x_kgpm3)},
               {"points", c.generic.points}}},
      {"lambda", lam},
      {"checks", checks},
      {"bulk_density",
       main.mass_model == "sphere"
           ? "grain mass per bed area of the DEM bed with LAMMPS sphere masses (phi rho_s 4/3 r): forces are per "
             "monolayer and the monolayer is treated as unit thickness (design §7.2)"
           : "grain mass per bed area with unit-thickness disc masses (phi rho_s, docs/physics.md D7)"},
      {"projectile_mass_convention",
       main.mass_model == "sphere"
           ? "projectile_convention sphere_monolayer: the DRFT projectile's mass is the DEM projectile's SPHERE mass "
             "4/3 pi R^3 rho_p (numerically, kg per monolayer), so that Pi_q = zeta0 R^2 / m matches the DEM; drft "
             "run computes it from projectile.density_kgpm3 (docs/calibration.md section 2)"
           : "projectile_convention per_metre: the DRFT projectile's mass is the disc mass per metre, pi R^2 rho_p "
             "(docs/physics.md D16)"},
      {"projectile", {{"radius_m", Rp}, {"density_kgpm3", spec.projectile.density_kgpm3},
                      {"mass_per_length_kgpm", mp},
                      {"mass_convention", to_string(convention)},
                      {"pi_q", num(zeta0 * Rp * Rp / mp)},
                      {"pi_i", num(lambda_value * rho_beds * Rp * Rp / mp)}}},
      {"wall_seconds", wall_seconds},
      {"metadata", run_metadata()}};
  if (n_beds > 1) prov["replicas"] = replica_json;  // absent for one bed (media made before replicas)

  c.medium.name = spec.name;
  c.medium.alpha = AlphaModel::fourier(zeta0, to_coefficients(c.generic));
  c.medium.lambda = lambda_value;
  c.medium.bulk_density_kgpm3 = rho_beds;
  c.medium.projectile_convention = convention;
  c.medium.provenance = prov;

  // Tabulated model from the raw grid (needs a full rectangular grid spanning [-90, 90]).
  const auto& bd = spec.beta_deg;
  const auto& gd = spec.gamma_deg;
  if (c.table.size() == bd.size() * gd.size() && bd.size() >= 2 && gd.size() >= 2 && bd.front() == -90 &&
      bd.back() == 90 && gd.front() == -90 && gd.back() == 90) {
    std::vector<double> b, g, ax, az;
    for (double v : bd) b.push_back(deg_to_rad(v));
    for (double v : gd) g.push_back(deg_to_rad(v));
    for (const auto& p : c.table) {
      ax.push_back(p.alpha0_x);
      az.push_back(p.alpha0_z);
    }
    auto t = std::make_shared<const AlphaTable>(b, g, ax, az, false);
    if (t->eval(0.0, kPi / 2).z > 0) {
      c.table_medium.name = spec.name + "_table";
      c.table_medium.alpha = AlphaModel::table(t);
      c.table_medium.lambda = lambda_value;
      c.table_medium.bulk_density_kgpm3 = rho_beds;
      c.table_medium.projectile_convention = convention;
      json tp = prov;
      tp["alpha_model"] = "raw measured alpha0 table (bilinear), same runs as the Fourier medium";
      c.table_medium.provenance = tp;
      c.has_table_medium = true;
    }
  }

  // --- the same medium with the speed-dependent lambda (issue: lambda falls with Fr) ------
  json lambda_speed = nullptr;
  if (spec.lambda.enabled && !c.lambda_runs.empty()) {
    c.lambda_power = calib::fit_lambda_power(c.lambda_runs, rho_beds);
    const calib::LambdaPowerFit& pf = c.lambda_power;
    lambda_speed = {{"valid", pf.valid},
                    {"model", "lambda(u) = lambda_ref (u / reference_froude)^-exponent, u = v_n / sqrt(g R)"},
                    {"method", "weighted least squares of ln(lambda_i) on ln(Fr_i) over the lambda runs of every bed"}};
    if (!pf.valid) {
      lambda_speed["reason"] = pf.reason;
    } else {
      lambda_speed["lambda_ref"] = pf.lambda_ref;
      lambda_speed["lambda_ref_se"] = pf.lambda_ref_se;
      lambda_speed["exponent"] = pf.exponent;
      lambda_speed["exponent_se"] = pf.exponent_se;
      lambda_speed["reference_froude"] = pf.reference_froude;
      lambda_speed["reduced_chi2"] = pf.reduced_chi2;
      const double p = std::clamp(pf.exponent, 0.0, 1.0);  // the medium's range (docs/physics.md)
      if (p != pf.exponent) lambda_speed["note"] = "exponent outside [0, 1]: the medium uses " + std::to_string(p);
      c.speed_medium = c.medium;
      c.speed_medium.name = spec.name + "_lambda_speed";
      c.speed_medium.lambda = pf.lambda_ref;
      c.speed_medium.lambda_exponent = p;
      c.speed_medium.lambda_reference_froude = pf.reference_froude;
      json sp = prov;
      sp["lambda_speed"] = lambda_speed;
      c.speed_medium.provenance = sp;
      c.has_speed_medium = true;
    }
  }

  // --- calibration.json -----------------------------------------------------
  json runs = json::array();
  for (const auto& a : c.runs) {
    const RunResult& r = *a.run;
    json j = r.spec.to_json();
    j["alpha_x_npm3"] = num(a.alpha.alpha_x_npm3);
    j["alpha_z_npm3"] = num(a.alpha.alpha_z_npm3);
    j["alpha_x_se_npm3"] = num(a.alpha.se_x_npm3);
    j["alpha_z_se_npm3"] = num(a.alpha.se_z_npm3);
    j["alpha0_x_kgpm3"] = num(a.alpha.alpha_x_npm3 / a.gravity_mps2);
    j["alpha0_z_kgpm3"] = num(a.alpha.alpha_z_npm3 / a.gravity_mps2);
    j["gravity_mps2"] = a.gravity_mps2;
    j["fit_valid"] = a.alpha.valid;
    j["fit_samples"] = a.alpha.samples;
    j["fit_depth_range_m"] = {num(a.alpha.depth_lo_m), num(a.alpha.depth_hi_m)};
    if (a.alpha.constant_depth) {
      j["mean_fx_per_length_npm2"] = mean_json(a.alpha.mx);
      j["mean_fz_per_length_npm2"] = mean_json(a.alpha.mz);
      j["depth_m"] = num(a.alpha.mean_depth_m);
    } else {
      j["fit_fx_per_length_npm2"] = line_json(a.alpha.fx);  // against depth [m]: slope in N/m^3
      j["fit_fz_per_length_npm2"] = line_json(a.alpha.fz);
    }
    j["inertial_number_max"] = num(a.inertial_max);
    j["inertial_number_mean"] = num(a.inertial_mean);
    j["dt_s"] = r.dt_s;
    j["steps"] = r.steps;
    j["wall_seconds"] = r.wall_seconds;
    j["removed_grains"] = r.removed_grains;
    j["from_cache"] = r.from_cache;
    if (!r.dt_warning.empty()) j["dt_warning"] = r.dt_warning;
    runs.push_back(j);
  }
  json cal = {{"name", spec.name},
              {"config", spec.resolved},
              {"bed", prov["bed"]},
              {"alpha_z_0_90_npm3", num(c.alpha_z_0_90_npm3)},
              {"alpha_z_0_90_se_npm3", num(c.alpha_z_0_90_se_npm3)},
              {"bulk_density_kgpm3", rho_beds},
              {"fourier_generic", fourier_json(c.generic)},
              {"lambda", lam},
              {"checks", checks},
              {"runs", runs},
              {"wall_seconds", wall_seconds},
              {"metadata", run_metadata()}};
  if (n_beds > 1) cal["replicas"] = replica_json;
  if (!lambda_speed.is_null()) cal["lambda_speed"] = lambda_speed;
  if (c.has_full) cal["fourier_full"] = fourier_json(c.full);
  else if (spec.fourier_full) cal["fourier_full"] = "not determined by this grid (rank deficient)";
  if (wide) cal["wide_bed"] = {{"grains", wide->grains}, {"width_m", wide->width_m}, {"depth_m", wide->depth_m}};
  if (gbed) cal["gravity_bed"] = {{"gravity_mps2", gbed->gravity_mps2}, {"packing_fraction", gbed->packing_fraction},
                                  {"bulk_density_kgpm3", gbed->bulk_density_kgpm3}};
  c.calibration_json = cal;
  return c;
}

std::string table_csv(const Calibration& c) {
  std::ostringstream o;
  o.precision(10);
  o << "beta_deg,gamma_deg,alpha0_x_kgpm3,alpha0_z_kgpm3,se_x_kgpm3,se_z_kgpm3,fit_x_kgpm3,fit_z_kgpm3\n";
  for (std::size_t i = 0; i < c.table.size(); ++i) {
    const auto& p = c.table[i];
    const calib::AlphaValue f = calib::eval_fourier(c.generic, p.beta_rad, p.gamma_rad);
    o << rad_to_deg(p.beta_rad) << ',' << rad_to_deg(p.gamma_rad) << ',' << p.alpha0_x << ',' << p.alpha0_z << ','
      << c.table_se_x[i] << ',' << c.table_se_z[i] << ',' << f.x << ',' << f.z << '\n';
  }
  return o.str();
}

}  // namespace drft::calibration
