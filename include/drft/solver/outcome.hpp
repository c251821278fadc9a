// Outcome classification (design §3, D11), fed by the event log.
#pragma once

#include "drft/solver/impact.hpp"

namespace drft {

// At rest: roll-out when the final lowest-point depth <= kappa * d_max AND the
// centre travelled >= rollout_travel_over_radius * R horizontally after d_max;
// full-stop otherwise. (Ricochet is decided at surface exit; unresolved at T_max
// or solver failure, always with a reason.) `r` must hold d_max and x at d_max.
void classify_at_rest(const OutcomeOptions& options, ImpactResult& r, const ScaledState& end);

}  // namespace drft
