#include "drft/dem/work_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "drft/common/work_bounds.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {

void check_dem_work(const DemWork& w, const DemLimits& l) {
  const double steps = w.duration_s / w.dt_s;
  check_bound({"time.dt_s", w.dt_s, steps, "steps over " + w.duration, l.max_steps,
               "raise time.max_steps, take a larger time.dt_s or a shorter run"});
  if (w.sample_every_steps > 0) {
    check_bound({"output.sample_every_steps", static_cast<double>(w.sample_every_steps),
                 std::floor(steps / w.sample_every_steps) + 1.0, "trajectory rows over " + w.duration, l.max_rows,
                 "raise output.max_rows or sample less often"});
  }
  if (w.frame_every_s > 0) {
    check_bound({"output.frame_every_s", w.frame_every_s, std::floor(w.duration_s / w.frame_every_s) + 1.0,
                 "frames over " + w.duration, l.max_frames, "raise output.max_frames or write frames less often"});
  }
}

double deposit_time_step_s(const DepositSpec& d, const ContactLaw& law) {
  if (d.dt_s > 0.0) return d.dt_s;
  const double r = 0.5 * d.mean_diameter_m * (1.0 - d.polydispersity);
  const double thickness = d.thickness_m > 0.0 ? d.thickness_m : d.mean_diameter_m;
  const double m = grain_mass(d.mass_model, d.density_kgpm3, r, thickness);
  double tc = 0.0;
  if (law.params.normal == NormalModel::Hooke) {
    tc = hooke_contact_time_s(0.5 * m, law.params.hooke_stiffness_npm);
  } else {
    // The deposit's column (grains on a loose lattice, about two diameters squared each) falling freely.
    const double column = 2.0 * d.grain_count * d.mean_diameter_m * d.mean_diameter_m / d.width_m;
    const double v = std::max(std::sqrt(2.0 * d.gravity_mps2 * column), 0.05);
    tc = std::min(hertz_contact_time_s(0.5 * m, 0.5 * r, law.e_eff_pa, v), hertz_contact_time_s(m, r, law.e_eff_pa, v));
  }
  return tc / d.steps_per_contact;
}

}  // namespace drft::dem
