// Plane walls of the box: a floor at z = floor_z_m (z is depth, positive down)
// and optional side walls at x = left_x_m and x = right_x_m. The top is open.
// A wall is a body of infinite radius and mass made of the grain material, so
// grain-wall contacts use the grain's radius and mass as R_eff and m_eff.
#pragma once

namespace drft::dem {

enum class WallId : int { Floor = 0, Left = 1, Right = 2 };
inline constexpr int kWallCount = 3;

struct BoxWalls {
  bool has_floor = true;
  double floor_z_m = 0.0;     // floor position [m] (grains live at z < floor_z_m)
  bool has_sides = true;
  double left_x_m = 0.0;      // [m]
  double right_x_m = 1.0;     // [m]
  double width_m() const { return right_x_m - left_x_m; }
};

}  // namespace drft::dem
