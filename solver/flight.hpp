// Private: exact ballistic flight in scaled units (gravity = +1 along z).
#pragma once

#include <cmath>
#include <limits>

#include "drft/solver/state.hpp"

namespace drft::detail {

inline ScaledState fly(const ScaledState& s, double t) {
  ScaledState o = s;
  o.x += s.vx * t;
  o.z += s.vz * t + 0.5 * t * t;
  o.vz += t;
  o.phi += s.omega * t;
  return o;
}

// Time until the lowest point reaches the surface (depth z + 1 = 0) from a state
// above it (depth <= 0); 0 when touching and moving down.
inline double time_to_surface(const ScaledState& s) {
  const double d0 = s.depth();
  if (d0 >= 0 && s.vz > 0) return 0.0;
  const double disc = s.vz * s.vz - 2.0 * d0;
  return -s.vz + std::sqrt(std::max(0.0, disc));
}

}  // namespace drft::detail
