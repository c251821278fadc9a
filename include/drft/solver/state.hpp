// The dimensionless state of the disc (design §2.4, D3).
// Lengths / R, time / sqrt(R/g), velocities / sqrt(g R), omega * sqrt(R/g).
// z is the depth of the CENTRE (positive down); the lowest point is at depth z + 1.
#pragma once

#include <array>

namespace drft {

struct ScaledState {
  double x = 0, z = 0, phi = 0;      // centre position / R, orientation [rad] (from +x toward +z)
  double vx = 0, vz = 0, omega = 0;  // velocity / sqrt(gR), spin * sqrt(R/g)

  double depth() const { return z + 1.0; }  // lowest-point depth / R
  std::array<double, 6> to_array() const { return {x, z, phi, vx, vz, omega}; }
  static ScaledState from(const double* y) { return {y[0], y[1], y[2], y[3], y[4], y[5]}; }
};

inline constexpr int kStateSize = 6;

}  // namespace drft
