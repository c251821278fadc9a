// Half Verlet list (each pair once, stored in the row of the lower index, rows
// sorted by the partner index) built from a cell list, with per-grain skins.
//
// Every grain i gets an allowance a_i, the distance it may move before the
// list must be rebuilt; a pair is listed when its centre distance at the build
// is below r_i + r_j + a_i + a_j, and the list is rebuilt as soon as some grain
// has moved more than its own allowance (so no contact can be missed: the gap
// of an unlisted pair shrinks by at most a_i + a_j). The base allowance is half
// the skin (HOOMD distanceCheck). With a horizon h > 0, a moving grain gets the
// distance it is predicted to cover in h, |v| h + |F|/m h^2/2 (capped), so a
// few fast ejecta no longer trigger a full rebuild every few steps; they carry
// a longer row instead and are searched with a wider cell stencil.
//
// Tangential and rolling spring history lives in arrays parallel to the list
// and is carried across rebuilds by particle-id pair with a merge of the sorted
// rows (LAMMPS fix NEIGH_HISTORY semantics: a pair keeps its springs as long as
// it stays in contact). Buffers are reused between builds.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "drft/dem/cell_grid.hpp"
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
  // horizon_s <= 0: every grain has allowance skin/2 (the classic Verlet list).
  explicit NeighborList(double skin_m = 0.0, double horizon_s = 0.0)
      : skin_m_(skin_m), horizon_s_(horizon_s) {}

  double skin_m() const { return skin_m_; }
  double horizon_s() const { return horizon_s_; }
  // Build from scratch, carrying over history of pairs present in the old list.
  void build(const Particles& p);
  // True when some grain has moved more than its allowance since the last build (or has a
  // non-finite position, so that the caller's state check runs before any rebuild).
  bool needs_rebuild(const Particles& p) const;
  // Allowances of the last build (>= skin/2) and their maximum.
  const std::vector<double>& allowance() const { return allowance_; }
  double max_allowance() const { return max_allowance_; }
  // Positions at the last build.
  const std::vector<double>& x_ref() const { return x_ref_; }
  const std::vector<double>& z_ref() const { return z_ref_; }
  std::size_t builds() const { return builds_; }

  // CSR rows: partners of i are neighbors()[row_start()[i] .. row_start()[i+1]).
  const std::vector<int>& row_start() const { return row_start_; }
  const std::vector<int>& neighbors() const { return neighbors_; }
  std::vector<double>& xi_t() { return xi_t_; }
  std::vector<double>& xi_roll() { return xi_roll_; }
  // Pair constants beside the list: R_i R_j / (R_i + R_j) and m_i m_j / (m_i + m_j).
  const std::vector<double>& r_eff() const { return r_eff_; }
  const std::vector<double>& m_eff() const { return m_eff_; }
  std::size_t pair_count() const { return neighbors_.size(); }

  // Cell grid of the last build (used for intruder candidate searches).
  using Grid = CellGrid;
  const Grid& grid() const { return grid_; }

  // History of pairs with a non-zero spring.
  std::vector<PairHistory> export_history() const;
  // Set springs of listed pairs (pairs not in the list are ignored).
  void import_history(const std::vector<PairHistory>& h);

 private:
  void compute_allowances(const Particles& p);
  bool wide(std::size_t i) const { return allowance_[i] > 0.5 * skin_m_; }
  void collect_wide_pairs(const Particles& p);
  void build_rows(const Particles& p);
  void carry_history();
  void pair_constants(const Particles& p);

  double skin_m_;
  double horizon_s_;
  std::size_t builds_ = 0;
  Grid grid_;
  std::vector<double> allowance_;
  double max_allowance_ = 0.0;
  bool any_wide_ = false;
  std::vector<std::pair<int, int>> wide_pairs_;  // (row, partner) of pairs with a wide grain
  std::vector<int> row_start_{0}, new_start_;
  std::vector<int> neighbors_, new_nb_;
  std::vector<double> xi_t_, xi_roll_, new_xt_, new_xr_;
  std::vector<double> r_eff_, m_eff_;
  std::vector<double> x_ref_, z_ref_;  // positions at the last build
};

// All pairs (i < j) with centre distance < r_i + r_j + cutoff_extra, brute force O(N^2).
std::vector<std::pair<int, int>> brute_force_pairs(const Particles& p, double cutoff_extra_m);

}  // namespace drft::dem
