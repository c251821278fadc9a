// Granular beds: deposit polydisperse discs into a box, settle them under
// gravity, measure the free surface, re-gravitate to another g.
//
// Frame: x in [left, right] of the box, z depth positive down. After settling
// the bed is shifted vertically so that the measured free surface is z = 0 and
// the floor is at z = depth > 0.
//
// Stopping rule (settle and relax): after a minimum time, the run stops at the
// first check where the mean kinetic energy per grain is below
// ke_fraction * m_mean g d_mean (m_mean, d_mean: mean grain mass and diameter).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/dem/contact_law.hpp"
#include "drft/dem/particles.hpp"
#include "drft/dem/simulation.hpp"
#include "drft/dem/walls.hpp"

namespace drft::dem {

struct Bed {
  Particles grains;
  BoxWalls walls;
  ContactState contacts;
  double gravity_mps2 = 9.81;     // gravity the bed is in equilibrium with
  double surface_z_m = 0.0;       // measured free surface (0 after normalisation)
  MassModel mass_model = MassModel::Slab;
  double thickness_m = 1.0;       // slab thickness [m] (slab model; 1 for disc and sphere)
  double density_kgpm3 = 2500.0;
  double inertia_factor = 0.5;
  nlohmann::json info = nlohmann::json::object();  // provenance (contact law, settle stats, ...)
};

struct SettleSpec {
  double ke_fraction = 1e-4;   // stop when KE per grain < ke_fraction * m g d
  double min_time_s = 0.0;     // <= 0: the free-fall time of the initial column
  double max_time_s = 5.0;
  double check_every_s = 0.0;  // <= 0: 200 steps
};

struct DepositSpec {
  int grain_count = 500;
  double width_m = 0.05;
  double mean_diameter_m = 2.4e-3;
  double polydispersity = 0.15;   // radii uniform in [r (1 - p), r (1 + p)]
  double density_kgpm3 = 2500.0;
  MassModel mass_model = MassModel::Slab;
  double thickness_m = 0.0;       // slab thickness [m]; <= 0: the mean grain diameter
  double inertia_factor = 0.5;
  std::uint64_t seed = 1;
  double gravity_mps2 = 9.81;
  double dt_s = 0.0;              // <= 0: from the contact time at the settling speed
  double steps_per_contact = 30.0;
  bool allow_coarse_dt = false;   // run even when a given dt > t_c / 5
  SettleSpec settle;
};

struct SettleReport {
  double time_s = 0.0;
  std::int64_t steps = 0;
  double ke_per_grain_over_mgd = 0.0;
  bool converged = false;
  double dt_s = 0.0;
  double max_overlap_over_diameter = 0.0;
  std::string warning;   // time-step warning, if any
};

// Progress callback: (simulated time, stop-time bound).
using ProgressFn = std::function<void(double, double)>;

// A long settle or relax run in resumable stages. Every `stage_s` of simulated time the state goes
// through a Bed (exactly as a resumed run reads it back: grains, contacts), `on_stage` may store it,
// and the next stage starts from it; so a run resumed from a stored stage is bit-identical to one
// that was never interrupted. Runs shorter than one stage are unchanged by staging.
struct SettleStages {
  double stage_s = 0.0;  // simulated time per stage [s]; <= 0: one stage
  std::function<void(const Bed&, const SettleReport&)> on_stage;  // state and report at a stage end
  double resumed_time_s = 0.0;     // simulated time already run by the stored stage resumed from [s]
  std::int64_t resumed_steps = 0;  // steps already run by it
};

// Initial loose deposit: a jittered lattice of grains above the floor, at rest.
Bed deposit_grains(const DepositSpec& spec);

// Run a bed to rest at its gravity (spec.settle rule); updates grains and contacts.
SettleReport settle_bed(Bed& bed, const ContactLaw& law, const SettleSpec& settle, double dt_s,
                        const ProgressFn& progress = nullptr, const SettleStages& stages = {});

// deposit_grains + settle_bed + measure/normalise surface + spatial sort.
Bed build_bed(const DepositSpec& spec, const ContactLaw& law, SettleReport* report = nullptr,
              const ProgressFn& progress = nullptr);

// Lowering gravity at once releases the elastic energy of the old load: grains leave with speeds v
// ~ sqrt(g_old delta) and rise about (g_old / g_new) delta. At the Moon (ratio 6, delta ~ 2 % of d)
// that is a tenth of a grain; at Bennu (ratio 1.6e5) the paper bed flies metres high. So when
// (g_old / g_new) x (largest overlap / d) > 1 the bed is depressurised quasi-statically: gravity falls
// geometrically, kDepressuriseSecondsPerEfold per e-fold (many times the bed's elastic response time
// at every load on it), before the relax rule; otherwise (and when gravity rises) it switches at once.
inline constexpr double kDepressuriseSecondsPerEfold = 0.1;  // [s]
bool needs_gravity_ramp(const Bed& bed, const ContactLaw& law, double new_gravity_mps2, double dt_s);

// Switch gravity (ramped, see above) and relax (the paper's "depressurised" bed); keeps the packing.
SettleReport regravitate_bed(Bed& bed, const ContactLaw& law, double new_gravity_mps2,
                             const SettleSpec& relax, double dt_s, const ProgressFn& progress = nullptr,
                             const SettleStages& stages = {});

// Free surface: mean over bins (width 2 d_mean, away from the side walls) of the
// top (z - r) of the highest grain whose centre lies in the bin.
double measure_surface_z(const Particles& grains, const BoxWalls& walls);
// Shift the bed vertically so that surface_z == 0.
void normalise_surface(Bed& bed);
// 2D packing fraction: sum of pi r^2 of grains whose centres lie in the window
// [left + margin, right - margin] x [surface + margin, floor - margin], over its area.
double packing_fraction(const Bed& bed, double margin_m);
// Reorder grains along horizontal strips (cache locality); remaps contact ids.
void sort_spatially(Bed& bed);

// A simulation of the bed (grains, walls, contact history) at the bed's gravity.
Simulation make_simulation(const Bed& bed, const ContactLaw& law, double dt_s, double skin_m = 0.0,
                           const FreezeOptions& freeze = {});
// Copy grains and contact history back from a simulation.
void store_state(Bed& bed, const Simulation& sim);

}  // namespace drft::dem
