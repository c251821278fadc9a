#include "drft/dem/pair_forces.hpp"

#include <algorithm>
#include <cmath>

#include "pair_kernel.hpp"

namespace drft::dem {

namespace {

// The pair loop, plain or with frozen grains (Freeze): a pair of two frozen grains is skipped (its
// force is static: no relative motion, springs unchanged); at a full step every pair is evaluated
// and its force recorded as the reference; otherwise a frozen grain whose pair force leaves its
// reference by more than the tolerance is woken.
template <bool Freeze>
PairForceStats pair_loop(const ContactLaw& law, NeighborList& list, double dt, Particles& p, const FreezeView* fv) {
  const std::vector<int>& start = list.row_start();
  const int* nb = list.neighbors().data();
  const double* reff = list.r_eff().data();
  const double* meff = list.m_eff().data();
  double* xt = list.xi_t().data();
  double* xr = list.xi_roll().data();
  const double* x = p.x_m.data();
  const double* z = p.z_m.data();
  const double* rad = p.radius_m.data();
  const double* vx = p.vx_mps.data();
  const double* vz = p.vz_mps.data();
  const double* w = p.omega_radps.data();
  const double* mass = p.mass_kg.data();
  double* fx = p.fx_n.data();
  double* fz = p.fz_n.data();
  double* tq = p.torque_nm.data();
  std::size_t contacts = 0;
  double max_overlap = 0.0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], zi = z[i], ri = rad[i];
    double fxi = 0.0, fzi = 0.0, tqi = 0.0;
    bool frozen_i = false;
    if constexpr (Freeze) frozen_i = fv->frozen[i] != 0;
    for (int k = start[i]; k < start[i + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const auto j = static_cast<std::size_t>(nb[kk]);
      bool frozen_j = false;
      if constexpr (Freeze) {
        frozen_j = fv->frozen[j] != 0;
        if (frozen_i && frozen_j && !fv->full) continue;
      }
      const double dx = xi - x[j], dz = zi - z[j];
      const double rsum = ri + rad[j];
      const double r2 = dx * dx + dz * dz;
      if (r2 >= rsum * rsum) {
        if (xt[kk] != 0.0) xt[kk] = 0.0;  // a store only when a contact has just opened
        if (xr[kk] != 0.0) xr[kk] = 0.0;
        if constexpr (Freeze) {
          if (fv->full) fv->fref_x[kk] = fv->fref_z[kk] = 0.0;
        }
        continue;
      }
      const double r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      const double nx = dx * inv_r, nz = dz * inv_r;
      const double delta = rsum - r;
      const double r_eff = reff[kk];
      const detail::PairResult c = detail::contact(law, nx, nz, delta, r_eff, meff[kk], vx[i] - vx[j], vz[i] - vz[j],
                                                   ri * w[i] + rad[j] * w[j], w[i] - w[j], dt, xt[kk], xr[kk]);
      if constexpr (Freeze) {
        if (fv->full) {
          fv->fref_x[kk] = c.fx;
          fv->fref_z[kk] = c.fz;
        } else if (frozen_i || frozen_j) {
          // Wake on a change larger than the tolerance times the grain's weight or the reference force.
          const double change = std::hypot(c.fx - fv->fref_x[kk], c.fz - fv->fref_z[kk]);
          const std::size_t f = frozen_i ? i : j;
          const double scale = std::max(fv->weight_mps2 * mass[f], std::hypot(fv->fref_x[kk], fv->fref_z[kk]));
          if (change > fv->tolerance * scale) fv->wake->push_back(static_cast<int>(f));
        }
      }
      fxi += c.fx;
      fzi += c.fz;
      fx[j] -= c.fx;
      fz[j] -= c.fz;
      tqi += -(ri - 0.5 * delta) * c.ft + r_eff * c.froll;
      tq[j] += -(rad[j] - 0.5 * delta) * c.ft - r_eff * c.froll;
      ++contacts;
      max_overlap = std::max(max_overlap, delta);
    }
    fx[i] += fxi;
    fz[i] += fzi;
    tq[i] += tqi;
  }
  return {contacts, max_overlap};
}

}  // namespace

PairForceStats add_pair_forces(const ContactLaw& law, NeighborList& list, double dt, Particles& p) {
  return pair_loop<false>(law, list, dt, p, nullptr);
}

PairForceStats add_pair_forces(const ContactLaw& law, NeighborList& list, double dt, Particles& p, const FreezeView& view) {
  return pair_loop<true>(law, list, dt, p, &view);
}

}  // namespace drft::dem
