// Units, frame and named physical helpers.
//
// Frame (docs/physics.md D1): x horizontal (launch direction +x), z is DEPTH, positive
// downward, free surface at z = 0, gravity along +z. The DEM uses the same frame.
// All interfaces are SI; angles are degrees in JSON/CLI and radians in code.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace drft {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Gravity presets [m/s^2]. Earth, Moon and Bennu are the seed paper's values
// (9.81, 1.62, 6.27e-5); Mars 3.71 and Ceres 0.28 are standard surface values.
struct GravityPreset {
  const char* name;
  double g_mps2;
};
inline constexpr GravityPreset kGravityPresets[] = {
    {"earth", 9.81}, {"moon", 1.62}, {"mars", 3.71}, {"bennu", 6.27e-5}, {"ceres", 0.28}};

// Preset value by name, or nullopt.
std::optional<double> gravity_preset(const std::string& name);
// Name of the preset whose value equals g exactly, or "" when none does.
std::string gravity_name(double g_mps2);
// "earth, moon, ..." for error messages.
std::string gravity_preset_names();

// Froude number Fr = v / sqrt(g L), L = projectile radius (docs/physics.md D2).
inline double froude(double speed_mps, double g_mps2, double length_m) {
  return speed_mps / std::sqrt(g_mps2 * length_m);
}
// Speed [m/s] for a Froude number.
inline double speed_from_froude(double fr, double g_mps2, double length_m) {
  return fr * std::sqrt(g_mps2 * length_m);
}
// Time scale sqrt(L/g) [s] and velocity scale sqrt(g L) [m/s].
inline double time_scale(double g_mps2, double length_m) { return std::sqrt(length_m / g_mps2); }
inline double velocity_scale(double g_mps2, double length_m) { return std::sqrt(g_mps2 * length_m); }

}  // namespace drft
