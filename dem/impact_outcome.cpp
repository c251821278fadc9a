#include "drft/dem/impact_outcome.hpp"

#include <algorithm>
#include <cmath>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::dem {

std::string to_string(RestRule r) { return r == RestRule::Speed ? "speed" : "excursion"; }
RestRule parse_rest_rule(const std::string& name) {
  if (name == "speed") return RestRule::Speed;
  if (name == "excursion") return RestRule::Excursion;
  throw ConfigError("outcome.rest_rule", "outcome.rest_rule = \"" + name + "\": unknown choice; valid: excursion, speed");
}

ImpactClassifier::ImpactClassifier(const ImpactOutcomeOptions& options, const ClassifierGeometry& geometry)
    : o_(options),
      geo_(geometry),
      t_scale_s_(time_scale(geometry.gravity_mps2, geometry.radius_m)),
      v_scale_mps_(velocity_scale(geometry.gravity_mps2, geometry.radius_m)),
      t_max_s_(options.t_max_scaled * t_scale_s_) {}

bool ImpactClassifier::update(const ProjectileState& s) {
  if (decided_) return true;
  const double R = geo_.radius_m;
  const double depth = s.z_m + R - geo_.surface_z_m;
  if (s.grain_contacts > 0 && !touched_) {
    touched_ = true;
    verdict_.first_contact_time_s = s.t_s;
  }
  if (depth > verdict_.max_depth_m) {
    verdict_.max_depth_m = depth;
    verdict_.x_at_max_depth_m = s.x_m;
  }
  verdict_.final_depth_m = depth;
  verdict_.final_x_m = s.x_m;
  if (check_ricochet(s, depth)) return true;
  if (o_.rest_rule == RestRule::Excursion ? check_rest_excursion(s) : check_rest_speed(s)) return true;
  if ((geo_.left_limit_m && s.x_m - R < *geo_.left_limit_m) || (geo_.right_limit_m && s.x_m + R > *geo_.right_limit_m)) {
    decide(Outcome::Unresolved, "bed_edge", s.t_s);
    return true;
  }
  if (s.t_s >= t_max_s_) {
    decide(Outcome::Unresolved, "t_max", s.t_s);
    return true;
  }
  return false;
}

bool ImpactClassifier::check_ricochet(const ProjectileState& s, double depth) {
  if (!touched_ || s.grain_contacts != 0 || depth >= 0.0 || s.vz_mps >= 0.0) return false;
  const double apex = -depth + s.vz_mps * s.vz_mps / (2.0 * geo_.gravity_mps2);  // lowest point above the surface
  if (apex < o_.ricochet_min_apex_over_radius * geo_.radius_m) return false;     // a hop: simulate through it
  verdict_.exit_speed_mps = std::hypot(s.vx_mps, s.vz_mps);
  verdict_.exit_angle_deg = rad_to_deg(std::atan2(-s.vz_mps, s.vx_mps));
  decide(Outcome::Ricochet, "ricochet", s.t_s);
  return true;
}

void ImpactClassifier::push_window(const Sample& q) {
  const std::uint64_t idx = front_index_ + window_.size();
  window_.push_back(q);
  auto value = [this](std::uint64_t i, int k) {
    const Sample& w = window_[static_cast<std::size_t>(i - front_index_)];
    return k == 0 ? w.x : k == 1 ? w.z : w.phi;
  };
  auto push = [&](std::deque<std::uint64_t>& d, int k, bool is_min) {
    const double v = value(idx, k);
    while (!d.empty() && (is_min ? value(d.back(), k) >= v : value(d.back(), k) <= v)) d.pop_back();
    d.push_back(idx);
  };
  push(min_x_, 0, true);
  push(max_x_, 0, false);
  push(min_z_, 1, true);
  push(max_z_, 1, false);
  push(min_phi_, 2, true);
  push(max_phi_, 2, false);
}

bool ImpactClassifier::check_rest_excursion(const ProjectileState& s) {
  const double window = o_.rest_window_scaled * t_scale_s_;
  push_window({s.t_s, s.x_m, s.z_m, s.phi_rad});
  // Keep exactly one sample at or before t - window: it starts the window.
  while (window_.size() >= 2 && window_[1].t <= s.t_s - window) {
    window_.pop_front();
    ++front_index_;
    for (auto* d : {&min_x_, &max_x_, &min_z_, &max_z_, &min_phi_, &max_phi_}) {
      while (!d->empty() && d->front() < front_index_) d->pop_front();
    }
  }
  const Sample& start = window_.front();
  if (!touched_ || start.t < verdict_.first_contact_time_s || start.t > s.t_s - window) return false;
  auto at = [this](const std::deque<std::uint64_t>& d) -> const Sample& {
    return window_[static_cast<std::size_t>(d.front() - front_index_)];
  };
  const double range_x = at(max_x_).x - at(min_x_).x, range_z = at(max_z_).z - at(min_z_).z;
  const double range_phi = at(max_phi_).phi - at(min_phi_).phi;
  if (std::hypot(range_x, range_z) >= o_.rest_excursion_over_radius * geo_.radius_m) return false;
  if (range_phi >= o_.rest_rotation_rad) return false;
  classify_at_rest(start.t, start.x, start.z + geo_.radius_m - geo_.surface_z_m);
  return true;
}

bool ImpactClassifier::check_rest_speed(const ProjectileState& s) {
  const double speed = std::hypot(s.vx_mps, s.vz_mps) + std::fabs(s.omega_radps) * geo_.radius_m;
  if (!touched_ || speed >= o_.rest_speed_scaled * v_scale_mps_) {
    rest_since_s_ = -1.0;
    return false;
  }
  if (rest_since_s_ < 0.0) rest_since_s_ = s.t_s;
  if (s.t_s - rest_since_s_ < o_.rest_dwell_scaled * t_scale_s_) return false;
  classify_at_rest(s.t_s, s.x_m, s.z_m + geo_.radius_m - geo_.surface_z_m);
  return true;
}

void ImpactClassifier::classify_at_rest(double t_end, double x_end, double depth_end) {
  verdict_.final_depth_m = depth_end;
  verdict_.final_x_m = x_end;
  const bool shallow = depth_end <= o_.kappa * verdict_.max_depth_m;
  const bool travelled = std::fabs(x_end - verdict_.x_at_max_depth_m) >= o_.rollout_travel_over_radius * geo_.radius_m;
  decide(shallow && travelled ? Outcome::RollOut : Outcome::FullStop, "rest", t_end);
}

void ImpactClassifier::decide(Outcome o, const char* reason, double t_end) {
  verdict_.outcome = o;
  verdict_.reason = reason;
  verdict_.end_time_s = t_end;
  decided_ = true;
}

}  // namespace drft::dem
