// The DEM system and its velocity-Verlet integrator (with rotation).
//
//   v(t+dt/2) = v(t) + dt/2 a(t);  x(t+dt) = x(t) + dt v(t+dt/2)
//   a(t+dt)   = F(x(t+dt), v(t+dt/2)) / m + g;  v(t+dt) = v(t+dt/2) + dt/2 a(t+dt)
//
// the same for (phi, omega) with the torque; velocity-dependent contact terms
// (damping, spring increments) use the half-step velocities, as in LAMMPS
// fix nve/sphere. Gravity acts along +z (z is depth, positive down).
#pragma once

#include <cstdint>
#include <vector>

#include "drft/common/error.hpp"
#include "drft/dem/bodies.hpp"
#include "drft/dem/contact_law.hpp"
#include "drft/dem/neighbor_list.hpp"
#include "drft/dem/pair_forces.hpp"
#include "drft/dem/particles.hpp"
#include "drft/dem/wall_contacts.hpp"
#include "drft/dem/walls.hpp"

namespace drft::dem {

// The state of a run became unphysical (non-finite numbers, grains passing through each other):
// the run fails (exit status 3; in a campaign, that case only).
class DemStateError : public SolverError {
 public:
  using SolverError::SolverError;
};

// Frozen grains (an exact shortcut for the quiet part of a bed): a grain that, at this many
// consecutive full steps, moves slower than speed_scaled sqrt(g d) (d the mean grain diameter,
// also for r |omega|) and whose net force is within accel_over_g m g of balancing its weight is
// frozen: its velocity is set to zero and it is no longer integrated; pairs of two frozen grains
// are not evaluated (their force is static). It is woken, with its complete force, as soon as a
// pair force on it moves from its value at the last full step by more than force_change times the
// larger of the grain's weight m g and that force (a new contact included), a body (projectile,
// plate) touches it, at a full step it lies in a disc body's awake zone (body_margin_radii), or,
// at a full step, its net force leaves the balance. Every check_every_steps steps, and after every neighbour-list
// rebuild, a full step evaluates every pair. Thresholds are scaled with g, so they are the same
// at every gravity in Froude units.
struct FreezeOptions {
  bool enabled = false;
  double speed_scaled = 0.05;
  double accel_over_g = 0.1;
  double force_change = 0.1;
  int check_every_steps = 20;
  int quiet_checks = 3;
  // The bed is at rest when the run starts: at step 0 every quiet grain freezes at once (its
  // residual settling motion is dropped) instead of after quiet_checks checks.
  bool at_start = true;
  // Awake zone: at every full step a grain whose surface lies within body_margin_radii disc radii
  // of a disc body's surface is woken and kept awake, so that the grains carrying a slow
  // projectile's small forces are always integrated (0: off, only touched grains wake).
  double body_margin_radii = 0.0;
};

struct SimulationOptions {
  double gravity_mps2 = 9.81;  // along +z
  double dt_s = 1e-5;
  double skin_m = 0.0;         // Verlet skin; <= 0 selects 0.3 * mean grain radius
  // Horizon of the speed-adaptive allowances [steps] (NeighborList); 0 = every
  // grain may move skin/2 between rebuilds. Results do not depend on it.
  double skin_horizon_steps = 50.0;
  FreezeOptions freeze;
};

// Everything a restart needs besides positions and velocities.
struct ContactState {
  std::vector<PairHistory> pairs;
  std::vector<WallHistory> walls;
};

class Simulation {
 public:
  Simulation(Particles grains, const ContactLaw& law, const BoxWalls& walls,
             const SimulationOptions& options);

  // Bodies may be added at any time; returns the body index.
  int add_disc(const DiscBody& disc);
  int add_plate(const PlateBody& plate);

  // One velocity-Verlet step. Throws DemStateError when the state becomes unphysical: a
  // non-finite position or velocity (checked before every neighbour-list rebuild, which any
  // non-finite position triggers) or an overlap larger than the smallest grain radius (every step).
  void step();
  void run_steps(std::int64_t n) { for (std::int64_t k = 0; k < n; ++k) step(); }

  double time_s() const { return time_s_; }
  std::int64_t steps() const { return steps_; }
  double dt_s() const { return options_.dt_s; }
  double gravity_mps2() const { return options_.gravity_mps2; }
  void set_gravity(double g_mps2) { options_.gravity_mps2 = g_mps2; }
  double skin_m() const { return nlist_.skin_m(); }
  const ContactLaw& law() const { return law_; }
  const BoxWalls& walls() const { return walls_; }

  const Particles& grains() const { return grains_; }
  // Direct access for set-up code (zeroing velocities, launching). Call
  // refresh() after moving grains by hand.
  Particles& mutable_grains() { return grains_; }
  void refresh();

  int disc_count() const { return static_cast<int>(discs_.size()); }
  int plate_count() const { return static_cast<int>(plates_.size()); }
  DiscBody& disc(int k) { return discs_[static_cast<std::size_t>(k)].body; }
  const DiscBody& disc(int k) const { return discs_[static_cast<std::size_t>(k)].body; }
  PlateBody& plate(int k) { return plates_[static_cast<std::size_t>(k)].body; }
  const PlateBody& plate(int k) const { return plates_[static_cast<std::size_t>(k)].body; }

  ContactState export_contacts() const;
  void import_contacts(const ContactState& state);

  // Diagnostics.
  std::size_t neighbor_builds() const { return nlist_.builds(); }
  const NeighborList& neighbor_list() const { return nlist_; }
  std::size_t grain_contact_count() const { return contact_count_; }
  double max_overlap_m() const { return max_overlap_m_; }
  // Frozen grains: how many now, and the grain-steps actually integrated so far (the effective
  // count is steps() x grains).
  std::size_t frozen_count() const { return frozen_count_; }
  double integrated_grain_steps() const { return integrated_grain_steps_; }
  bool frozen(std::size_t i) const { return !frozen_.empty() && frozen_[i] != 0; }

 private:
  struct BodyNeighbors {
    std::vector<int> ids;
    std::vector<double> xi_t, xi_roll;
    double x_ref = 0.0, z_ref = 0.0;
    double allowance = 0.0;  // distance the body may move before its candidates are refreshed
    std::size_t list_build = 0;
    double wall_xi_t[kWallCount] = {0.0, 0.0, 0.0};
  };
  struct DiscEntry {
    DiscBody body;
    BodyNeighbors nb;
  };
  struct PlateEntry {
    PlateBody body;
    BodyNeighbors nb;
  };

  void check_state() const;
  bool freezing() const { return options_.freeze.enabled; }
  void build_reverse_pairs();
  void wake_grains();
  bool in_awake_zone(std::size_t i) const;
  void update_frozen_set();
  void check_overlap() const;
  void kick_drift();
  void kick();
  void update_lists();
  // Forces at the current state; springs advance by v_t dt only when update_history.
  void compute_forces(bool update_history);
  void pair_forces();
  void wall_forces();
  void disc_forces(DiscEntry& d);
  void plate_forces(PlateEntry& p);
  void rebuild_disc(DiscEntry& d);
  void rebuild_plate(PlateEntry& p);
  void rebuild_body(BodyNeighbors& nb, double x, double z, double vx, double vz, double reach,
                    const PlateBody* pl);
  void carry_body_history(BodyNeighbors& nb, std::vector<int>& ids);

  Particles grains_;
  ContactLaw law_;
  BoxWalls walls_;
  SimulationOptions options_;
  NeighborList nlist_;
  WallContacts wall_contacts_;
  double rmax_ = 0.0;           // largest grain radius
  double rmin_ = 0.0;           // smallest grain radius (overlap bound)
  std::vector<int> body_ids_;   // scratch for body candidate searches
  std::vector<DiscEntry> discs_;
  std::vector<PlateEntry> plates_;
  double time_s_ = 0.0;
  std::int64_t steps_ = 0;
  std::size_t contact_count_ = 0;
  double max_overlap_m_ = 0.0;
  double hist_dt_ = 0.0;  // spring increment time of the current force evaluation
  // Frozen grains (FreezeOptions).
  std::vector<unsigned char> frozen_, quiet_checks_;
  std::vector<double> fref_x_, fref_z_;     // reference pair forces, parallel to the list
  std::vector<int> rev_start_, rev_slot_;   // for grain j: list slots where j is the partner
  std::vector<int> wake_;                   // grains to wake after this step's forces
  bool full_step_ = true;
  std::int64_t next_full_step_ = 0;
  std::size_t frozen_count_ = 0;
  double integrated_grain_steps_ = 0.0;
};

}  // namespace drft::dem
