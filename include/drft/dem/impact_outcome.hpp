// Outcome rules for a projectile in grains (docs/physics.md D11 and D17), as a classifier fed
// one projectile state at a time, so that `drft dem impact`, `drft dem map` and runs made by
// other engines (LAMMPS) are judged by exactly the same code. Depth is that of the lowest
// point below the bed's initial surface (z down); lengths in units of R, times in sqrt(R/g).
//
//   ricochet : after first contact the projectile has no grain contact, its lowest point is
//              above the surface and it moves up, and the ballistic apex of its lowest point
//              is >= ricochet_min_apex_over_radius R above the surface (D17: 0.3 R, about one
//              grain diameter at D/d = 6.7); a lower hop is simulated through.
//   rest     : (rule "excursion", D17) over a trailing window of rest_window_scaled the
//              centre's excursion (the diagonal of its bounding box) stays below
//              rest_excursion_over_radius R and its rotation range below rest_rotation_rad;
//              the end time is the window's start. (Rule "speed", D12: |v| + |omega| R <
//              rest_speed_scaled sqrt(gR) for rest_dwell_scaled.)
//   at rest  : roll_out when the lowest-point depth at the end is <= kappa d_max AND the centre
//              moved >= rollout_travel_over_radius R horizontally after d_max; full_stop otherwise.
//   bed_edge : the projectile comes within edge_margin of a side wall: unresolved ("bed_edge").
//   t_max    : unresolved ("t_max").
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "drft/common/outcome.hpp"

namespace drft::dem {

enum class RestRule { Excursion, Speed };
std::string to_string(RestRule r);                 // "excursion" | "speed"
RestRule parse_rest_rule(const std::string& name);  // the same names (caller validates)

struct ImpactOutcomeOptions {
  double kappa = 0.5;
  double rollout_travel_over_radius = 2.0;
  RestRule rest_rule = RestRule::Excursion;
  double rest_window_scaled = 1.0;            // excursion rule: trailing window / sqrt(R/g)
  double rest_excursion_over_radius = 0.02;   // excursion rule: centre excursion / R
  double rest_rotation_rad = 0.02;            // excursion rule: rotation range [rad]
  double rest_speed_scaled = 1e-2;            // speed rule: (|v| + |omega| R) / sqrt(gR)
  double rest_dwell_scaled = 1.0;             // speed rule: time below the threshold / sqrt(R/g)
  double ricochet_min_apex_over_radius = 0.3; // ricochet guard: apex of the lowest point / R (D17)
  double t_max_scaled = 100.0;                // unresolved beyond this / sqrt(R/g)
};

// One state of the projectile (SI, z depth down).
struct ProjectileState {
  double t_s = 0.0;
  double x_m = 0.0, z_m = 0.0, phi_rad = 0.0;
  double vx_mps = 0.0, vz_mps = 0.0, omega_radps = 0.0;
  int grain_contacts = 0;
};

struct OutcomeVerdict {
  Outcome outcome = Outcome::Unresolved;
  std::string reason;                   // ricochet | rest | bed_edge | t_max
  double first_contact_time_s = -1.0;   // -1: no contact yet
  double end_time_s = 0.0;              // rest: the window's start
  double max_depth_m = 0.0;             // lowest point below the initial surface
  double x_at_max_depth_m = 0.0;
  double final_depth_m = 0.0;
  double final_x_m = 0.0;
  // Ricochet: the state when the decision was made (just after the surface exit).
  double exit_speed_mps = 0.0;
  double exit_angle_deg = 0.0;          // above the horizontal, positive up
};

struct ClassifierGeometry {
  double gravity_mps2 = 9.81;
  double radius_m = 8.08e-3;
  double surface_z_m = 0.0;             // the bed's initial surface
  std::optional<double> left_limit_m;   // bed_edge when the centre's x - R falls below this
  std::optional<double> right_limit_m;  // ... or x + R rises above this
};

class ImpactClassifier {
 public:
  ImpactClassifier(const ImpactOutcomeOptions& options, const ClassifierGeometry& geometry);

  // Feed the next state (times strictly increasing). Returns true once the outcome is decided;
  // later calls change nothing.
  bool update(const ProjectileState& s);
  bool decided() const { return decided_; }
  const OutcomeVerdict& verdict() const { return verdict_; }
  // The time limit [s] (t_max_scaled sqrt(R/g)).
  double t_max_s() const { return t_max_s_; }

 private:
  struct Sample {
    double t, x, z, phi;
  };
  bool check_ricochet(const ProjectileState& s, double depth);
  bool check_rest_excursion(const ProjectileState& s);
  bool check_rest_speed(const ProjectileState& s);
  void push_window(const Sample& s);
  void classify_at_rest(double t_end, double x_end, double depth_end);
  void decide(Outcome o, const char* reason, double t_end);

  ImpactOutcomeOptions o_;
  ClassifierGeometry geo_;
  double t_scale_s_, v_scale_mps_, t_max_s_;
  bool decided_ = false;
  bool touched_ = false;  // a grain contact has been seen
  OutcomeVerdict verdict_;
  // Excursion rule: samples of the trailing window (the oldest at or before t - window) and
  // monotonic deques of window indices for the running min / max of x, z and phi.
  std::deque<Sample> window_;
  std::uint64_t front_index_ = 0;  // index of window_.front() in the sample sequence
  std::deque<std::uint64_t> min_x_, max_x_, min_z_, max_z_, min_phi_, max_phi_;
  double rest_since_s_ = -1.0;      // speed rule
};

}  // namespace drft::dem
