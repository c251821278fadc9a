#include "drft/solver/outcome.hpp"

#include <cmath>

namespace drft {

void classify_at_rest(const OutcomeOptions& o, ImpactResult& r, const ScaledState& end) {
  const double d_end = end.depth();
  const double travel = std::fabs(end.x - r.x_at_max_depth);
  const bool climbed_out = d_end <= o.kappa * r.max_depth_over_radius;
  const bool travelled = travel >= o.rollout_travel_over_radius;
  r.outcome = (climbed_out && travelled) ? Outcome::RollOut : Outcome::FullStop;
  r.reason.clear();
}

}  // namespace drft
