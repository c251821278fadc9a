// Driven intrusions for calibration (design §7.3): a plate of length L at
// orientation beta, or a disc, pushed at constant speed along direction gamma
// through a settled bed, with the grain force on it logged against depth.
//
// Angles (z-down world frame, see bodies.hpp): plate line u = (cos beta, -sin beta)
// (beta counter-clockwise from +x seen with z up, Li 2013); velocity
// v = speed (cos gamma, sin gamma), gamma = +pi/2 straight down. For motion toward
// +x these are exactly Li's (beta, gamma); the caller mirrors for other cases.
//
// Forces are those the grains exert on the body, in the world frame (z down):
// a plate pushed down feels fz_n < 0 (upward). Forces and torques are per metre of
// out-of-plane thickness: the slab's force divided by its thickness (mass conventions in
// particles.hpp), so they are in the DRFT's per-metre units (N/m, N m/m).
// Each sample is the time average over `sample_every_steps` steps (every step's
// force enters exactly one sample), stamped at the window's mid time and depth.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "drft/dem/bed.hpp"

namespace drft::dem {

struct PlateSpec {
  double length_m = 0.016;
  double half_thickness_m = 0.0;
  double beta_rad = 0.0;
  double gamma_rad = 1.5707963267948966;
  double speed_mps = 0.002;
  std::optional<double> x_m;         // start centre x; default: middle of the bed
  std::optional<double> start_depth_m;  // start centre depth; default: plate just above the surface
  double travel_m = 0.03;            // path length driven along gamma
  double dt_s = 0.0;                 // <= 0: from the contact time
  double steps_per_contact = 30.0;
  bool allow_coarse_dt = false;      // run even when a given dt > t_c / 5
  int sample_every_steps = 100;
};

struct DiscIntrusionSpec {
  double radius_m = 8.08e-3;
  double gamma_rad = 1.5707963267948966;
  double speed_mps = 0.01;
  double spin_radps = 0.0;
  std::optional<double> x_m;
  std::optional<double> start_depth_m;  // centre depth; default: lowest point at the surface
  double travel_m = 0.02;
  double dt_s = 0.0;
  double steps_per_contact = 30.0;
  bool allow_coarse_dt = false;
  int sample_every_steps = 100;
};

struct IntrusionSample {
  double t_s = 0.0;
  double x_m = 0.0, z_m = 0.0;   // body centre
  double depth_m = 0.0;          // centre depth below the initial surface
  double fx_npm = 0.0, fz_npm = 0.0;  // grain force on the body (window average) [N per metre of thickness]
  double torque_nmpm = 0.0;           // about the body centre [N m per metre of thickness]
  double contacts = 0.0;         // mean number of grain contacts
};

struct IntrusionResult {
  std::vector<IntrusionSample> samples;
  double dt_s = 0.0, collision_duration_s = 0.0;
  std::string dt_warning;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
};

struct IntrusionCallbacks {
  std::function<void(const Simulation&)> frame;
  double frame_every_s = 0.0;  // 0: no frames
  ProgressFn progress;  // (travelled, travel)
};

IntrusionResult run_plate_intrusion(const Bed& bed, const ContactLaw& law, const PlateSpec& spec,
                                    const IntrusionCallbacks& callbacks = {});
IntrusionResult run_disc_intrusion(const Bed& bed, const ContactLaw& law, const DiscIntrusionSpec& spec,
                                   const IntrusionCallbacks& callbacks = {});

// Least-squares slopes d(F/L)/d(depth) of the force per length over
// depth_lo <= depth <= depth_hi [N/m per m]; with length_m = 1 the force itself.
struct ForceSlope {
  double dfx_per_length_ddepth = 0.0;  // [N/m^3: (N per metre of thickness) per m of length per m of depth]
  double dfz_per_length_ddepth = 0.0;
  int samples = 0;
};
ForceSlope fit_force_slope(const IntrusionResult& r, double length_m, double depth_lo_m, double depth_hi_m);

}  // namespace drft::dem
