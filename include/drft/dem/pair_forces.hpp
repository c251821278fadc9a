// Grain-grain contact forces over the half neighbour list: for each listed
// pair that touches, the contact law with the pair constants (R_eff, m_eff)
// stored beside the list at its build; the springs of listed pairs that do
// not touch are cleared (a store only when a contact has just opened).
#pragma once

#include <cstddef>

#include "drft/dem/contact_law.hpp"
#include "drft/dem/neighbor_list.hpp"
#include "drft/dem/particles.hpp"

namespace drft::dem {

struct PairForceStats {
  std::size_t contacts = 0;
  double max_overlap_m = 0.0;
};

// Adds the contact forces and torques to p.fx_n, p.fz_n, p.torque_nm;
// springs advance by v_t dt (dt = 0: evaluate without advancing them).
PairForceStats add_pair_forces(const ContactLaw& law, NeighborList& list, double dt, Particles& p);

}  // namespace drft::dem
