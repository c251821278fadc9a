#include "drft/dem/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::dem {

double hertz_contact_time_s(double m_eff, double r_eff, double e_eff, double v) {
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v), 0.2);
}

double hooke_contact_time_s(double m_eff, double k) { return kPi * std::sqrt(m_eff / k); }

double shortest_contact_time_s(const ContactLaw& law, const Particles& grains, double v) {
  if (grains.size() == 0) return 0.0;
  std::size_t imin = 0;
  for (std::size_t i = 1; i < grains.size(); ++i) {
    if (grains.mass_kg[i] < grains.mass_kg[imin]) imin = i;
  }
  const double m = grains.mass_kg[imin], r = grains.radius_m[imin];
  const double speed = std::max(v, 1e-9);
  if (law.params.normal == NormalModel::Hooke) {
    return hooke_contact_time_s(0.5 * m, law.params.hooke_stiffness_npm);
  }
  const double pair = hertz_contact_time_s(0.5 * m, 0.5 * r, law.e_eff_pa, speed);
  const double wall = hertz_contact_time_s(m, r, law.e_eff_pa, speed);
  return std::min(pair, wall);
}

TimeStepChoice choose_time_step(const ContactLaw& law, const Particles& grains, double v,
                                double dt_given, double steps_per_contact) {
  TimeStepChoice c;
  c.collision_duration_s = shortest_contact_time_s(law, grains, v);
  c.dt_s = dt_given > 0.0 ? dt_given : c.collision_duration_s / steps_per_contact;
  c.steps_per_contact = c.collision_duration_s / c.dt_s;
  if (c.dt_s > c.collision_duration_s / 20.0) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "time step %.3g s is larger than t_c/20 (t_c = %.3g s at %.3g m/s): contacts are "
                  "resolved with only %.1f steps",
                  c.dt_s, c.collision_duration_s, v, c.steps_per_contact);
    c.warning = buf;
  }
  return c;
}

void enforce_time_step(const TimeStepChoice& c, bool allow_coarse) {
  if (allow_coarse || c.dt_s <= c.collision_duration_s / 5.0) return;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "time.dt_s = %.6g: larger than t_c/5 = %.3g s (t_c = %.3g s, the Hertz contact time of the smallest "
                "grains at the run's largest speed), so a contact would take %.2g steps; use a smaller dt, 0 for "
                "t_c/steps_per_contact, or set time.allow_coarse_dt to run it anyway",
                c.dt_s, c.collision_duration_s / 5.0, c.collision_duration_s, c.steps_per_contact);
  throw ConfigError("time.dt_s", buf);
}

}  // namespace drft::dem
