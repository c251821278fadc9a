// The work a DEM job asks for (steps, trajectory rows, frames), bounded before it starts:
// steps = duration / dt <= time.max_steps, rows = steps / output.sample_every_steps <=
// output.max_rows, frames = duration / output.frame_every_s <= output.max_frames
// (docs/errors.md, "Bounds on derived work"). Exceeding one is a ConfigError (exit 2).
#pragma once

#include <string>

#include "drft/dem/bed.hpp"
#include "drft/dem/contact_law.hpp"

namespace drft::dem {

struct DemLimits {
  double max_steps = 1e9;    // time.max_steps
  double max_rows = 1e7;     // output.max_rows (trajectory / force-log rows)
  double max_frames = 1e4;   // output.max_frames
};

struct DemWork {
  std::string duration;     // what sets the run's length, e.g. "outcome.t_max_scaled 100 (2.9 s)"
  double duration_s = 0;
  double dt_s = 0;          // the step the run will take
  int sample_every_steps = 0;  // 0: no trajectory
  double frame_every_s = 0;    // 0: no frames
};

void check_dem_work(const DemWork& work, const DemLimits& limits);

// The time step a deposit will take: time.dt_s when given, else t_c / steps_per_contact for the
// smallest grains at the free-fall speed over the deposit's estimated column (as build_bed
// chooses it once the grains exist).
double deposit_time_step_s(const DepositSpec& deposit, const ContactLaw& law);

}  // namespace drft::dem
