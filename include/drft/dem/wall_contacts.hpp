// Grain-wall contacts of the box (floor and side walls): spring history per
// grain and wall, and the candidate grains, i.e. those whose gap to some wall
// at the last neighbour-list build was below their allowance (the distance
// they may move before the next build). Only candidates are evaluated; the
// history of the others is zero (they cannot touch a wall before the next build).
#pragma once

#include <cstddef>
#include <vector>

#include "drft/dem/contact_law.hpp"
#include "drft/dem/neighbor_list.hpp"
#include "drft/dem/particles.hpp"
#include "drft/dem/walls.hpp"

namespace drft::dem {

// Grain-wall spring history (wall = WallId as int).
struct WallHistory {
  int i = 0;
  int wall = 0;
  double xi_t_m = 0.0;
  double xi_roll_m = 0.0;
};

class WallContacts {
 public:
  // Sizes the history for n grains (keeps it when the size is unchanged).
  void resize(std::size_t n);
  // Candidates from the positions and allowances of the last neighbour-list build.
  void select(const NeighborList& list, const Particles& p, const BoxWalls& walls);
  // Adds the wall forces and torques of the candidates; returns the largest overlap.
  double add_forces(const ContactLaw& law, const BoxWalls& walls, double dt, Particles& p);

  std::vector<WallHistory> export_history() const;
  void import_history(const std::vector<WallHistory>& h);
  std::size_t candidate_count() const { return candidates_.size(); }

 private:
  std::size_t n_ = 0;
  std::vector<double> xi_t_, xi_roll_;  // [wall * n + i]
  std::vector<int> candidates_;         // ascending ids
};

}  // namespace drft::dem
