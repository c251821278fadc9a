#include "drft/dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace drft::dem {

namespace {
constexpr std::size_t kMaxCellsPerGrain = 8;  // grid size cap (ejecta far from the bed)
}

void NeighborList::build_grid(const Particles& p, double cell) {
  const std::size_t n = p.size();
  double xmin = 0.0, xmax = 0.0, zmin = 0.0, zmax = 0.0;
  if (n > 0) {
    const auto [xlo, xhi] = std::minmax_element(p.x_m.begin(), p.x_m.end());
    const auto [zlo, zhi] = std::minmax_element(p.z_m.begin(), p.z_m.end());
    xmin = *xlo; xmax = *xhi; zmin = *zlo; zmax = *zhi;
  }
  const std::size_t cap = kMaxCellsPerGrain * n + 64;
  while (true) {
    grid_.nx = static_cast<int>((xmax - xmin) / cell) + 1;
    grid_.nz = static_cast<int>((zmax - zmin) / cell) + 1;
    if (static_cast<std::size_t>(grid_.nx) * static_cast<std::size_t>(grid_.nz) <= cap) break;
    cell *= 1.5;  // larger cells stay correct (the stencil still covers the cutoff)
  }
  grid_.x0 = xmin;
  grid_.z0 = zmin;
  grid_.cell = cell;
  const std::size_t ncell = static_cast<std::size_t>(grid_.nx) * static_cast<std::size_t>(grid_.nz);
  std::vector<int> cell_of(n);
  grid_.cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = std::min(grid_.nx - 1, static_cast<int>((p.x_m[i] - xmin) / cell));
    const int cz = std::min(grid_.nz - 1, static_cast<int>((p.z_m[i] - zmin) / cell));
    cell_of[i] = cz * grid_.nx + cx;
    ++grid_.cell_start[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) grid_.cell_start[c + 1] += grid_.cell_start[c];
  grid_.cell_items.assign(n, 0);
  std::vector<int> fill(grid_.cell_start.begin(), grid_.cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    grid_.cell_items[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of[i])]++)] = static_cast<int>(i);
  }
}

void NeighborList::build(const Particles& p) {
  const std::size_t n = p.size();
  const double rmax = p.max_radius();
  build_grid(p, std::max(2.0 * rmax + skin_m_, 1e-12));

  std::vector<int> new_start(n + 1, 0);
  std::vector<int> new_nb;
  new_nb.reserve(neighbors_.size() + 4 * n);
  const Grid& g = grid_;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = p.x_m[i], zi = p.z_m[i], ri = p.radius_m[i];
    const int cx = std::min(g.nx - 1, static_cast<int>((xi - g.x0) / g.cell));
    const int cz = std::min(g.nz - 1, static_cast<int>((zi - g.z0) / g.cell));
    const std::size_t row_begin = new_nb.size();
    for (int dz = -1; dz <= 1; ++dz) {
      const int zz = cz + dz;
      if (zz < 0 || zz >= g.nz) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = cx + dx;
        if (xx < 0 || xx >= g.nx) continue;
        const std::size_t c = static_cast<std::size_t>(zz * g.nx + xx);
        for (int k = g.cell_start[c]; k < g.cell_start[c + 1]; ++k) {
          const int j = g.cell_items[static_cast<std::size_t>(k)];
          if (j <= static_cast<int>(i)) continue;
          const double ddx = xi - p.x_m[static_cast<std::size_t>(j)];
          const double ddz = zi - p.z_m[static_cast<std::size_t>(j)];
          const double cut = ri + p.radius_m[static_cast<std::size_t>(j)] + skin_m_;
          if (ddx * ddx + ddz * ddz < cut * cut) new_nb.push_back(j);
        }
      }
    }
    std::sort(new_nb.begin() + static_cast<std::ptrdiff_t>(row_begin), new_nb.end());
    new_start[i + 1] = static_cast<int>(new_nb.size());
  }

  // Carry history over by (i, j): both rows are sorted by j.
  std::vector<double> new_xt(new_nb.size(), 0.0), new_xr(new_nb.size(), 0.0);
  const std::size_t old_rows = row_start_.size() - 1;
  for (std::size_t i = 0; i < n && i < old_rows; ++i) {
    int a = row_start_[i];
    const int a_end = row_start_[i + 1];
    for (int b = new_start[i]; b < new_start[i + 1] && a < a_end; ++b) {
      while (a < a_end && neighbors_[static_cast<std::size_t>(a)] < new_nb[static_cast<std::size_t>(b)]) ++a;
      if (a < a_end && neighbors_[static_cast<std::size_t>(a)] == new_nb[static_cast<std::size_t>(b)]) {
        new_xt[static_cast<std::size_t>(b)] = xi_t_[static_cast<std::size_t>(a)];
        new_xr[static_cast<std::size_t>(b)] = xi_roll_[static_cast<std::size_t>(a)];
      }
    }
  }
  row_start_.swap(new_start);
  neighbors_.swap(new_nb);
  xi_t_.swap(new_xt);
  xi_roll_.swap(new_xr);
  x_ref_ = p.x_m;
  z_ref_ = p.z_m;
  ++builds_;
}

bool NeighborList::needs_rebuild(const Particles& p) const {
  if (x_ref_.size() != p.size()) return true;
  const double lim2 = 0.25 * skin_m_ * skin_m_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x_m[i] - x_ref_[i], dz = p.z_m[i] - z_ref_[i];
    if (dx * dx + dz * dz > lim2) return true;
  }
  return false;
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
