// From plate-run results to the calibration: alpha per run, the measured
// alpha0(beta, gamma) table, Fourier fits, the checks (inertial number, speed
// halving, wall, gravity), lambda, and the media (Fourier and table).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/calibration/plate_runs.hpp"
#include "drft/calibration/spec.hpp"
#include "drft/dem/calibration.hpp"
#include "drft/solver/medium.hpp"

namespace drft::calibration {

// Bulk properties of a bed (window 3 grain diameters inside the walls, below the surface).
struct BedStats {
  double gravity_mps2 = 9.81;
  double mean_diameter_m = 0.0;
  double packing_fraction = 0.0;
  // Grain mass per unit bed area [kg/m^2 per metre of thickness, i.e. kg/m^3 for the
  // unit-thickness convention]: phi rho_s for disc masses, phi rho_s (4/3) r for sphere
  // masses (one monolayer treated as unit thickness, design §7.2).
  double bulk_density_kgpm3 = 0.0;
  double width_m = 0.0, depth_m = 0.0;
  std::size_t grains = 0;
  std::string mass_model;
  nlohmann::json info;  // the bed file's provenance
};
BedStats bed_stats(const dem::Bed& bed);

struct RunAnalysis {
  const RunResult* run = nullptr;
  calib::PlateAlpha alpha;         // [N/m^3]
  double gravity_mps2 = 9.81;
  double inertial_max = 0.0;       // at the shallowest fitted depth
  double inertial_mean = 0.0;      // at the mean fitted depth
};

struct Calibration {
  std::vector<RunAnalysis> runs;   // same order as the results
  std::vector<calib::AlphaPoint> table;  // grid runs, alpha0 [kg/m^3]
  std::vector<double> table_se_x, table_se_z;
  calib::FourierFit generic;
  bool has_full = false;
  calib::FourierFit full;
  calib::LambdaFit lambda;
  std::vector<calib::LambdaRun> lambda_runs;
  calib::LambdaPowerFit lambda_power;  // lambda(Fr) from the same runs
  bool has_speed_medium = false;
  Medium speed_medium;                 // the Fourier medium with lambda(u) (medium_lambda_speed.json)
  double alpha_z_0_90_npm3 = 0.0, alpha_z_0_90_se_npm3 = 0.0;  // measured (grid run), NaN if absent
  nlohmann::json checks;           // speed halving, wall, gravity, inertial-number summary
  Medium medium;                   // Fourier (generic) medium
  bool has_table_medium = false;
  Medium table_medium;             // raw table as a tabulated alpha model
  nlohmann::json calibration_json; // everything, for calibration.json
};

// `replicas`: the stats of the replica beds, in spec.replica_seeds order. With replicas, the table
// is the mean over the beds of each grid point (standard error: combine_replicas), lambda is fitted
// to the runs of every bed (each against its own bed's quasi-static line), the medium's bulk density
// is the beds' mean, and calibration.json's `replicas` gives the per-bed zeta0, lambda and spreads.
Calibration analyse(const CalibrationSpec& spec, const std::vector<RunResult>& results, const BedStats& main,
                    const BedStats* wide, const BedStats* gravity_bed, double wall_seconds,
                    const std::vector<BedStats>& replicas = {});

// The measured table as CSV: beta_deg,gamma_deg,alpha0_x_kgpm3,alpha0_z_kgpm3,se_x,se_z,
// fit_x,fit_z (generic Fourier), inertial_max, samples.
std::string table_csv(const Calibration& c);

}  // namespace drft::calibration
