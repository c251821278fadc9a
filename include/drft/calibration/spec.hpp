// `drft calibrate` configuration (data/configs/calibrate_*.json, docs/calibration.md):
// the bed to build, the plate, the (beta, gamma) grid, the checks and the lambda runs.
// Every key is read through ConfigReader (JSON paths in errors, unknown keys rejected).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/dem/dem_config.hpp"

namespace drft::calibration {

struct PlateSettings {
  double length_m = 0.01615;          // plate length L (~ projectile diameter D)
  double half_thickness_m = 0.0;      // capsule half-thickness
  double speed_mps = 0.006;           // quasi-static drive speed
  double max_depth_m = 0.025;         // deepest centre depth of a run (fit upper bound)
  double horizontal_depth_m = 0.016;  // centre depth of gamma = 0 runs (raised to extent + skip if needed)
  double horizontal_travel_m = 0.024; // path length of gamma = 0 runs
  double horizontal_skip_m = 0.008;   // start-up part of a gamma = 0 run left out of the mean
  double skip_depth_over_d = 2.0;     // fit starts this many grain diameters below full submersion
  double skip_travel_over_d = 2.0;    // and after this much travel
  double steps_per_contact = 20.0;    // dt = t_c / this (t_c at 10x the drive speed)
  int sample_every_steps = 200;       // force averaging window [steps]
};

struct GravityCheck {
  bool enabled = false;
  double gravity_mps2 = 1.62;
  std::vector<std::pair<double, double>> points_deg;  // (beta, gamma)
};

struct LambdaSettings {
  bool enabled = true;
  std::vector<double> froude;       // v / sqrt(g R) of the constant-speed runs
  double radius_m = 0.0;            // R in the Froude number; 0: L / 2
  int samples_per_run = 150;        // force windows per run (sets sample_every_steps)
};

struct ProjectileSettings {
  double radius_m = 0.008075;
  double density_kgpm3 = 2500.0;
};

struct CalibrationSpec {
  std::string name = "dem2d";
  std::string description;
  dem::BedJob bed;                  // inline `bed` section (a `drft dem bed` config)
  nlohmann::json bed_config;        // that section as given (cache key)
  PlateSettings plate;
  std::vector<double> beta_deg, gamma_deg;
  bool fourier_full = true;
  double inertial_target = 5e-3;
  bool speed_check = true;          // rerun (beta, gamma) at half speed
  std::pair<double, double> speed_check_deg{0.0, 90.0};
  bool wall_check = true;           // rerun (beta, gamma) on a wider bed
  double wall_width_factor = 1.5;
  std::pair<double, double> wall_check_deg{0.0, 90.0};
  GravityCheck gravity;
  LambdaSettings lambda;
  ProjectileSettings projectile;
  // Seeds of further beds, deposited and settled like the main bed but independently; the grid and
  // lambda runs are repeated on each and averaged (`replicas.seeds`; empty: the main bed only).
  std::vector<std::uint64_t> replica_seeds;
  nlohmann::json resolved;          // fully resolved config
};

// `config_dir` resolves relative paths inside the bed section.
CalibrationSpec read_calibration_spec(const nlohmann::json& root, const std::string& config_dir);

}  // namespace drft::calibration
