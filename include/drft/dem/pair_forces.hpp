// Grain-grain contact forces over the half neighbour list: for each listed
// pair that touches, the contact law with the pair constants (R_eff, m_eff)
// stored beside the list at its build; the springs of listed pairs that do
// not touch are cleared (a store only when a contact has just opened).
#pragma once

#include <cstddef>
#include <vector>

#include "drft/dem/contact_law.hpp"
#include "drft/dem/neighbor_list.hpp"
#include "drft/dem/particles.hpp"

namespace drft::dem {

struct PairForceStats {
  std::size_t contacts = 0;
  double max_overlap_m = 0.0;
};

// Adds the contact forces and torques to p.fx_n, p.fz_n, p.torque_nm;
// springs advance by v_t dt (dt = 0: evaluate without advancing them). lanes: 1 = one contact at a
// time; 2 or 4 = the touching pairs of blocks of rows gathered and the law evaluated in SIMD lanes
// (for the maps' law, hertz_material / tsuji / mindlin without rolling; other laws one at a time);
// 0 = the most the processor has. Every choice gives the same results bit for bit.
PairForceStats add_pair_forces(const ContactLaw& law, NeighborList& list, double dt, Particles& p, int lanes = 0);

// Frozen grains (simulation.hpp, FreezeOptions): which are frozen, the reference force of every
// listed pair (slots parallel to the list), whether this is a full step, the wake tolerance (a
// fraction of the larger of the frozen grain's weight and the pair's reference force), gravity
// [m/s^2] for the weight, and where woken grains are reported.
struct FreezeView {
  const unsigned char* frozen = nullptr;
  double* fref_x = nullptr;
  double* fref_z = nullptr;
  bool full = false;
  double tolerance = 0.0;
  double weight_mps2 = 0.0;
  std::vector<int>* wake = nullptr;
};

// The same with frozen grains: pairs of two frozen grains are skipped except at full steps, which
// record every pair's force as its reference; a frozen grain whose pair force moved from its
// reference by more than the tolerance is listed in view.wake (possibly more than once).
PairForceStats add_pair_forces(const ContactLaw& law, NeighborList& list, double dt, Particles& p, const FreezeView& view,
                               int lanes = 0);

}  // namespace drft::dem
