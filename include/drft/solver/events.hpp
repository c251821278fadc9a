// Named events of an impact: signed conditions with directions.
// The same table drives CVODE rootfinding and the fixed-step integrator.
#pragma once

#include <array>
#include <string>

#include "drft/solver/state.hpp"

namespace drft {

struct OutcomeOptions;

enum class Direction { Rising = 1, Falling = -1, Both = 0 };

enum class EventId { SurfaceExit = 0, MaxDepth = 1, Rest = 2 };
inline constexpr int kContactEventCount = 3;

struct EventDef {
  EventId id;
  const char* name;
  Direction direction;
};

// Events armed while the disc is in contact with the bed:
//  surface_exit: lowest-point depth z+1, falling through 0 -> body fully out (ricochet)
//  max_depth:    vertical velocity vz, falling through 0 -> deepest point of a descent
//  rest:         |v_c| + |omega| R - eps_v, falling through 0 -> at rest (D12)
// (surface_entry is solved in closed form during free flight: flight.hpp.)
inline constexpr std::array<EventDef, kContactEventCount> kContactEvents{{
    {EventId::SurfaceExit, "surface_exit", Direction::Falling},
    {EventId::MaxDepth, "max_depth", Direction::Falling},
    {EventId::Rest, "rest", Direction::Falling},
}};

// Values of the contact-event conditions for a state (indexed by EventId).
void contact_event_values(const ScaledState& s, double rest_speed_scaled, double* g);

// Does a change of g from `before` to `after` fire in `dir`?
inline bool crosses(double before, double after, Direction dir) {
  const bool rising = before < 0 && after >= 0;
  const bool falling = before > 0 && after <= 0;
  return (dir != Direction::Falling && rising) || (dir != Direction::Rising && falling);
}

}  // namespace drft
