// Half Verlet list (each pair once, stored in the row of the lower index, rows
// sorted by the partner index) built from a cell list, with a skin. The list
// is rebuilt when some grain has moved more than half the skin since the last
// build (HOOMD distanceCheck). Tangential and rolling spring history lives in
// arrays parallel to the list and is carried across rebuilds by particle-id
// pair (LAMMPS fix NEIGH_HISTORY semantics: a pair keeps its springs as long
// as it stays in contact).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "drft/dem/particles.hpp"

namespace drft::dem {

// One pair's history (ids are storage indices == stable ids).
struct PairHistory {
  int i = 0;            // lower id
  int j = 0;            // higher id
  double xi_t_m = 0.0;  // tangential spring displacement along t [m]
  double xi_roll_m = 0.0;  // rolling spring displacement [m]
};

class NeighborList {
 public:
  explicit NeighborList(double skin_m = 0.0) : skin_m_(skin_m) {}

  double skin_m() const { return skin_m_; }
  // Build from scratch, carrying over history of pairs present in the old list.
  void build(const Particles& p);
  // True when some grain has moved more than skin/2 since the last build.
  bool needs_rebuild(const Particles& p) const;
  std::size_t builds() const { return builds_; }

  // CSR rows: partners of i are neighbors()[row_start()[i] .. row_start()[i+1]).
  const std::vector<int>& row_start() const { return row_start_; }
  const std::vector<int>& neighbors() const { return neighbors_; }
  std::vector<double>& xi_t() { return xi_t_; }
  std::vector<double>& xi_roll() { return xi_roll_; }
  std::size_t pair_count() const { return neighbors_.size(); }

  // Cell grid of the last build (used for intruder candidate searches).
  struct Grid {
    double x0 = 0.0, z0 = 0.0, cell = 1.0;
    int nx = 0, nz = 0;
    std::vector<int> cell_start;   // size nx*nz+1
    std::vector<int> cell_items;   // particle ids, grouped by cell
  };
  const Grid& grid() const { return grid_; }

  // History of pairs with a non-zero spring.
  std::vector<PairHistory> export_history() const;
  // Set springs of listed pairs (pairs not in the list are ignored).
  void import_history(const std::vector<PairHistory>& h);

 private:
  void build_grid(const Particles& p, double cell);
  double skin_m_;
  std::size_t builds_ = 0;
  Grid grid_;
  std::vector<int> row_start_{0};
  std::vector<int> neighbors_;
  std::vector<double> xi_t_, xi_roll_;
  std::vector<double> x_ref_, z_ref_;  // positions at the last build
};

// All pairs (i < j) with centre distance < r_i + r_j + cutoff_extra, brute force O(N^2).
std::vector<std::pair<int, int>> brute_force_pairs(const Particles& p, double cutoff_extra_m);

}  // namespace drft::dem
