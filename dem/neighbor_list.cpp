#include "drft/dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace drft::dem {

namespace {
constexpr std::size_t kMaxCellsPerGrain = 8;  // grid size cap (ejecta far from the bed)
constexpr double kMaxAllowanceOverRadius = 2.0;  // a_i <= skin/2 + 2 r_max
}

void NeighborList::compute_allowances(const Particles& p) {
  const std::size_t n = p.size();
  const double half = 0.5 * skin_m_;
  allowance_.assign(n, half);
  max_allowance_ = half;
  any_wide_ = false;
  if (!(horizon_s_ > 0.0)) return;
  const double h = horizon_s_, cap = half + kMaxAllowanceOverRadius * p.max_radius();
  for (std::size_t i = 0; i < n; ++i) {
    const double v = std::sqrt(p.vx_mps[i] * p.vx_mps[i] + p.vz_mps[i] * p.vz_mps[i]);
    const double a = std::sqrt(p.fx_n[i] * p.fx_n[i] + p.fz_n[i] * p.fz_n[i]) * p.inv_mass[i];
    const double reach = v * h + 0.5 * a * h * h;
    if (reach > half) {
      allowance_[i] = std::min(reach, cap);
      max_allowance_ = std::max(max_allowance_, allowance_[i]);
      any_wide_ = true;
    }
  }
}

// Pairs with at least one wide grain, found from the wide side with a stencil
// that covers r_w + a_w + r_max + a_max; a pair of two wide grains is taken
// from the lower id only. Sorted by (row = lower id, partner).
void NeighborList::collect_wide_pairs(const Particles& p) {
  wide_pairs_.clear();
  if (!any_wide_) return;
  const Grid& g = grid_;
  const double rmax = p.max_radius();
  for (std::size_t w = 0; w < p.size(); ++w) {
    if (!wide(w)) continue;
    const double xw = p.x_m[w], zw = p.z_m[w], rw = p.radius_m[w], aw = allowance_[w];
    const int m = static_cast<int>(std::ceil((rw + aw + rmax + max_allowance_) / g.cell));
    const int cx = g.col(xw), cz = g.row(zw);
    for (int zz = std::max(0, cz - m); zz <= std::min(g.nz - 1, cz + m); ++zz) {
      for (int xx = std::max(0, cx - m); xx <= std::min(g.nx - 1, cx + m); ++xx) {
        const std::size_t c = static_cast<std::size_t>(zz * g.nx + xx);
        for (int k = g.cell_start[c]; k < g.cell_start[c + 1]; ++k) {
          const auto j = static_cast<std::size_t>(g.cell_items[static_cast<std::size_t>(k)]);
          if (j == w || (j < w && wide(j))) continue;
          const double dx = xw - p.x_m[j], dz = zw - p.z_m[j];
          const double cut = rw + p.radius_m[j] + (aw + allowance_[j]);
          if (dx * dx + dz * dz >= cut * cut) continue;
          const int lo = static_cast<int>(std::min(w, j)), hi = static_cast<int>(std::max(w, j));
          wide_pairs_.emplace_back(lo, hi);
        }
      }
    }
  }
  std::sort(wide_pairs_.begin(), wide_pairs_.end());
}

// Rows of grains with the base allowance: 3x3 cells (cell >= 2 r_max + skin),
// partners j > i that are not wide; then the pairs of wide grains of that row.
void NeighborList::build_rows(const Particles& p) {
  const std::size_t n = p.size();
  const Grid& g = grid_;
  new_start_.resize(n + 1);
  new_start_[0] = 0;
  new_nb_.clear();
  std::size_t e = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t row_begin = new_nb_.size();
    if (!any_wide_ || !wide(i)) {
      const double xi = p.x_m[i], zi = p.z_m[i], ri = p.radius_m[i];
      const int cx = g.col(xi), cz = g.row(zi);
      for (int zz = std::max(0, cz - 1); zz <= std::min(g.nz - 1, cz + 1); ++zz) {
        for (int xx = std::max(0, cx - 1); xx <= std::min(g.nx - 1, cx + 1); ++xx) {
          const std::size_t c = static_cast<std::size_t>(zz * g.nx + xx);
          for (int k = g.cell_start[c]; k < g.cell_start[c + 1]; ++k) {
            const int j = g.cell_items[static_cast<std::size_t>(k)];
            if (j <= static_cast<int>(i)) continue;
            const auto jj = static_cast<std::size_t>(j);
            if (any_wide_ && wide(jj)) continue;
            const double ddx = xi - p.x_m[jj], ddz = zi - p.z_m[jj];
            const double cut = ri + p.radius_m[jj] + skin_m_;
            if (ddx * ddx + ddz * ddz < cut * cut) new_nb_.push_back(j);
          }
        }
      }
    }
    for (; e < wide_pairs_.size() && wide_pairs_[e].first == static_cast<int>(i); ++e) {
      new_nb_.push_back(wide_pairs_[e].second);
    }
    std::sort(new_nb_.begin() + static_cast<std::ptrdiff_t>(row_begin), new_nb_.end());
    new_start_[i + 1] = static_cast<int>(new_nb_.size());
  }
}

// Carry history over by (i, j): old and new rows are both sorted by j.
void NeighborList::carry_history() {
  const std::size_t n = new_start_.size() - 1;
  new_xt_.assign(new_nb_.size(), 0.0);
  new_xr_.assign(new_nb_.size(), 0.0);
  const std::size_t old_rows = row_start_.size() - 1;
  for (std::size_t i = 0; i < n && i < old_rows; ++i) {
    auto a = static_cast<std::size_t>(row_start_[i]);
    const auto a_end = static_cast<std::size_t>(row_start_[i + 1]);
    for (auto b = static_cast<std::size_t>(new_start_[i]); b < static_cast<std::size_t>(new_start_[i + 1]) && a < a_end;
         ++b) {
      while (a < a_end && neighbors_[a] < new_nb_[b]) ++a;
      if (a < a_end && neighbors_[a] == new_nb_[b]) {
        new_xt_[b] = xi_t_[a];
        new_xr_[b] = xi_roll_[a];
      }
    }
  }
  row_start_.swap(new_start_);
  neighbors_.swap(new_nb_);
  xi_t_.swap(new_xt_);
  xi_roll_.swap(new_xr_);
}

void NeighborList::pair_constants(const Particles& p) {
  r_eff_.resize(neighbors_.size());
  m_eff_.resize(neighbors_.size());
  const std::size_t n = row_start_.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = p.radius_m[i], mi = p.mass_kg[i];
    for (auto k = static_cast<std::size_t>(row_start_[i]); k < static_cast<std::size_t>(row_start_[i + 1]); ++k) {
      const auto j = static_cast<std::size_t>(neighbors_[k]);
      r_eff_[k] = ri * p.radius_m[j] / (ri + p.radius_m[j]);
      m_eff_[k] = mi * p.mass_kg[j] / (mi + p.mass_kg[j]);
    }
  }
}

void NeighborList::build(const Particles& p) {
  compute_allowances(p);
  grid_.build(p.x_m, p.z_m, std::max(2.0 * p.max_radius() + skin_m_, 1e-12), kMaxCellsPerGrain);
  collect_wide_pairs(p);
  build_rows(p);
  carry_history();
  pair_constants(p);
  x_ref_.assign(p.x_m.begin(), p.x_m.end());
  z_ref_.assign(p.z_m.begin(), p.z_m.end());
  ++builds_;
}

bool NeighborList::needs_rebuild(const Particles& p) const {
  if (x_ref_.size() != p.size()) return true;
  const double* x = p.x_m.data();
  const double* z = p.z_m.data();
  const double* a = allowance_.data();
  bool out = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = x[i] - x_ref_[i], dz = z[i] - z_ref_[i];
    out |= !(dx * dx + dz * dz <= a[i] * a[i]);  // branch-free: vectorises; NaN counts as moved
  }
  return out;
}

std::vector<PairHistory> NeighborList::export_history() const {
  std::vector<PairHistory> out;
  for (std::size_t i = 0; i + 1 < row_start_.size(); ++i) {
    for (int k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (xi_t_[kk] != 0.0 || xi_roll_[kk] != 0.0) {
        out.push_back({static_cast<int>(i), neighbors_[kk], xi_t_[kk], xi_roll_[kk]});
      }
    }
  }
  return out;
}

void NeighborList::import_history(const std::vector<PairHistory>& h) {
  const int rows = static_cast<int>(row_start_.size()) - 1;
  for (const auto& e : h) {
    const int i = std::min(e.i, e.j), j = std::max(e.i, e.j);
    if (i < 0 || i >= rows) continue;
    const auto first = neighbors_.begin() + row_start_[static_cast<std::size_t>(i)];
    const auto last = neighbors_.begin() + row_start_[static_cast<std::size_t>(i) + 1];
    const auto it = std::lower_bound(first, last, j);
    if (it != last && *it == j) {
      const auto k = static_cast<std::size_t>(it - neighbors_.begin());
      xi_t_[k] = e.xi_t_m;
      xi_roll_[k] = e.xi_roll_m;
    }
  }
}

std::vector<std::pair<int, int>> brute_force_pairs(const Particles& p, double extra) {
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x_m[i] - p.x_m[j], dz = p.z_m[i] - p.z_m[j];
      const double cut = p.radius_m[i] + p.radius_m[j] + extra;
      if (dx * dx + dz * dz < cut * cut) out.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
  return out;
}

}  // namespace drft::dem
