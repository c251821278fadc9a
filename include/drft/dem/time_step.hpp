// Time step from the binary contact time (design §7.1).
//
// Hertz: t_c = 2.868 (m_eff^2 / (R_eff E_eff^2 v))^(1/5), v the largest expected
// normal approach speed (the prefactor is 3.2145 (15/16)^(2/5), checked by the
// HertzContact test against direct integration). Hooke: t_c = pi sqrt(m_eff/k).
// The step is t_c / steps_per_contact (30 by default); runs warn when a given
// dt is larger than t_c / 20 and refuse one above t_c / 5 (enforce_time_step).
#pragma once

#include <string>

#include "drft/dem/contact_law.hpp"
#include "drft/dem/particles.hpp"

namespace drft::dem {

double hertz_contact_time_s(double m_eff_kg, double r_eff_m, double e_eff_pa, double speed_mps);
double hooke_contact_time_s(double m_eff_kg, double k_npm);

// Shortest undamped contact time among grain-grain (smallest grains) and
// grain-wall contacts at approach speed `speed_mps`.
double shortest_contact_time_s(const ContactLaw& law, const Particles& grains, double speed_mps);

struct TimeStepChoice {
  double dt_s = 0.0;
  double collision_duration_s = 0.0;
  double steps_per_contact = 0.0;  // t_c / dt
  std::string warning;             // non-empty when dt > t_c / 20
};

// dt_given_s <= 0: choose t_c / steps_per_contact.
TimeStepChoice choose_time_step(const ContactLaw& law, const Particles& grains, double speed_mps,
                                double dt_given_s, double steps_per_contact = 30.0);

// A given time step above t_c / 5 resolves a contact with fewer than 5 steps, which no contact law
// survives: refused with a ConfigError naming time.dt_s, unless allow_coarse (time.allow_coarse_dt).
void enforce_time_step(const TimeStepChoice& choice, bool allow_coarse);

}  // namespace drft::dem
