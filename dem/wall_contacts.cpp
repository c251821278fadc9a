#include "drft/dem/wall_contacts.hpp"

#include <algorithm>

#include "pair_kernel.hpp"

namespace drft::dem {

namespace {

// Overlaps with the floor, left and right walls (> 0 in contact).
struct WallOverlaps {
  double d[kWallCount];
};
inline WallOverlaps overlaps(const BoxWalls& w, double x, double z, double r) {
  return {{z + r - w.floor_z_m, w.left_x_m - (x - r), x + r - w.right_x_m}};
}

}  // namespace

void WallContacts::resize(std::size_t n) {
  if (n == n_ && xi_t_.size() == kWallCount * n) return;
  n_ = n;
  xi_t_.assign(kWallCount * n, 0.0);
  xi_roll_.assign(kWallCount * n, 0.0);
  candidates_.clear();
  for (std::size_t i = 0; i < n; ++i) candidates_.push_back(static_cast<int>(i));
}

void WallContacts::select(const NeighborList& list, const Particles& p, const BoxWalls& walls) {
  const bool on[kWallCount] = {walls.has_floor, walls.has_sides, walls.has_sides};
  const std::vector<double>& allowance = list.allowance();
  candidates_.clear();
  for (std::size_t i = 0; i < n_; ++i) {
    const WallOverlaps o = overlaps(walls, list.x_ref()[i], list.z_ref()[i], p.radius_m[i]);
    bool near = false;
    for (int w = 0; w < kWallCount; ++w) near = near || (on[w] && o.d[w] + allowance[i] > 0.0);
    if (near) {
      candidates_.push_back(static_cast<int>(i));
      continue;
    }
    for (int w = 0; w < kWallCount; ++w) {
      const std::size_t h = static_cast<std::size_t>(w) * n_ + i;
      if (xi_t_[h] != 0.0) xi_t_[h] = 0.0;  // out of contact until the next build
      if (xi_roll_[h] != 0.0) xi_roll_[h] = 0.0;
    }
  }
}

double WallContacts::add_forces(const ContactLaw& law, const BoxWalls& walls, double dt, Particles& p) {
  const double nxs[kWallCount] = {0.0, 1.0, -1.0}, nzs[kWallCount] = {-1.0, 0.0, 0.0};
  const bool on[kWallCount] = {walls.has_floor, walls.has_sides, walls.has_sides};
  double max_overlap = 0.0;
  for (const int id : candidates_) {
    const auto i = static_cast<std::size_t>(id);
    const double r = p.radius_m[i];
    const WallOverlaps o = overlaps(walls, p.x_m[i], p.z_m[i], r);
    for (int w = 0; w < kWallCount; ++w) {
      const std::size_t h = static_cast<std::size_t>(w) * n_ + i;
      if (!on[w] || o.d[w] <= 0.0) {
        if (xi_t_[h] != 0.0) xi_t_[h] = 0.0;  // avoid a store per grain per wall
        if (xi_roll_[h] != 0.0) xi_roll_[h] = 0.0;
        continue;
      }
      const detail::PairResult c =
          detail::contact(law, nxs[w], nzs[w], o.d[w], r, p.mass_kg[i], p.vx_mps[i], p.vz_mps[i],
                          r * p.omega_radps[i], p.omega_radps[i], dt, xi_t_[h], xi_roll_[h]);
      p.fx_n[i] += c.fx;
      p.fz_n[i] += c.fz;
      p.torque_nm[i] += -(r - 0.5 * o.d[w]) * c.ft + r * c.froll;
      max_overlap = std::max(max_overlap, o.d[w]);
    }
  }
  return max_overlap;
}

std::vector<WallHistory> WallContacts::export_history() const {
  std::vector<WallHistory> out;
  for (int w = 0; w < kWallCount; ++w) {
    for (std::size_t i = 0; i < n_; ++i) {
      const std::size_t h = static_cast<std::size_t>(w) * n_ + i;
      if (xi_t_[h] != 0.0 || xi_roll_[h] != 0.0) {
        out.push_back({static_cast<int>(i), w, xi_t_[h], xi_roll_[h]});
      }
    }
  }
  return out;
}

void WallContacts::import_history(const std::vector<WallHistory>& hist) {
  for (const auto& e : hist) {
    if (e.i < 0 || static_cast<std::size_t>(e.i) >= n_ || e.wall < 0 || e.wall >= kWallCount) continue;
    const std::size_t h = static_cast<std::size_t>(e.wall) * n_ + static_cast<std::size_t>(e.i);
    xi_t_[h] = e.xi_t_m;
    xi_roll_[h] = e.xi_roll_m;
  }
}

}  // namespace drft::dem
