#include "drft/solver/events.hpp"

#include <cmath>

namespace drft {

void contact_event_values(const ScaledState& s, double rest_speed_scaled, double* g) {
  g[static_cast<int>(EventId::SurfaceExit)] = s.depth();
  g[static_cast<int>(EventId::MaxDepth)] = s.vz;
  g[static_cast<int>(EventId::Rest)] = std::sqrt(s.vx * s.vx + s.vz * s.vz) + std::fabs(s.omega) - rest_speed_scaled;
}

}  // namespace drft
