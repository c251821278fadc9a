#include "drft/dem/pair_forces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

#include "contact_batch.hpp"
#include "pair_kernel.hpp"

namespace drft::dem {

namespace {

// Whether a frozen grain's pair force moved from its reference by more than the tolerance times the
// larger of the grain's weight and the reference force: change > tol * max(weight, |ref|), the
// magnitudes by std::hypot. A cheap test first decides the common case, no wake, exactly as the
// hypot test would: hypot(a, b) <= 2 (|a| + |b|) and hypot(c, d) >= (|c| + |d|) / 2 (hypot's error is
// far below the factor sqrt(2) between the bounds and the magnitude); so with tol >= 0,
// 2 (|a| + |b|) <= tol * max(weight, (|c| + |d|) / 2) implies change <= tol * scale (a NaN anywhere
// fails the test, or leaves the lower scale at the weight, which the scale is not below either).
bool force_moved(double dfx, double dfz, double ref_x, double ref_z, double weight, double tol) {
  const double bound = 2.0 * (std::fabs(dfx) + std::fabs(dfz));
  const double scale_low = std::max(weight, 0.5 * (std::fabs(ref_x) + std::fabs(ref_z)));
  if (tol >= 0.0 && bound <= tol * scale_low) return false;
  const double change = std::hypot(dfx, dfz);
  const double scale = std::max(weight, std::hypot(ref_x, ref_z));
  return change > tol * scale;
}

// The arrays of the pair loop.
struct PairArrays {
  const int* start;
  const int* nb;
  const double* reff;
  const double* meff;
  double* xt;
  double* xr;
  const double *x, *z, *rad, *vx, *vz, *w, *mass;
  double *fx, *fz, *tq;
  std::size_t contacts = 0;
  double max_overlap = 0.0;
};

PairArrays pair_arrays(NeighborList& list, Particles& p) {
  return {list.row_start().data(), list.neighbors().data(), list.r_eff().data(), list.m_eff().data(),
          list.xi_t().data(), list.xi_roll().data(), p.x_m.data(), p.z_m.data(), p.radius_m.data(),
          p.vx_mps.data(), p.vz_mps.data(), p.omega_radps.data(), p.mass_kg.data(), p.fx_n.data(),
          p.fz_n.data(), p.torque_nm.data()};
}

// After a contact's force on i (fx, fz) at slot kk: the full step's reference, or the wake check of a
// frozen end.
inline void freeze_contact(const FreezeView& fv, const PairArrays& a, std::size_t kk, std::size_t i, std::size_t j,
                           bool frozen_i, bool frozen_j, double fx, double fz) {
  if (fv.full) {
    fv.fref_x[kk] = fx;
    fv.fref_z[kk] = fz;
  } else if (frozen_i || frozen_j) {
    const std::size_t f = frozen_i ? i : j;
    if (force_moved(fx - fv.fref_x[kk], fz - fv.fref_z[kk], fv.fref_x[kk], fv.fref_z[kk], fv.weight_mps2 * a.mass[f],
                    fv.tolerance)) {
      fv.wake->push_back(static_cast<int>(f));
    }
  }
}

// Row i of the list, one contact at a time: plain or with frozen grains (Freeze): a pair of two
// frozen grains is skipped (its force is static: no relative motion, springs unchanged); at a full
// step every pair is evaluated and its force recorded as the reference; otherwise a frozen grain
// whose pair force leaves its reference by more than the tolerance is woken.
template <bool Freeze>
void scalar_row(const ContactLaw& law, double dt, PairArrays& a, const FreezeView* fv, std::size_t i) {
  const double xi = a.x[i], zi = a.z[i], ri = a.rad[i];
  double fxi = 0.0, fzi = 0.0, tqi = 0.0;
  bool frozen_i = false;
  if constexpr (Freeze) frozen_i = fv->frozen[i] != 0;
  for (int k = a.start[i]; k < a.start[i + 1]; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const auto j = static_cast<std::size_t>(a.nb[kk]);
    bool frozen_j = false;
    if constexpr (Freeze) {
      frozen_j = fv->frozen[j] != 0;
      if (frozen_i && frozen_j && !fv->full) continue;
    }
    const double dx = xi - a.x[j], dz = zi - a.z[j];
    const double rsum = ri + a.rad[j];
    const double r2 = dx * dx + dz * dz;
    if (r2 >= rsum * rsum) {
      if (a.xt[kk] != 0.0) a.xt[kk] = 0.0;  // a store only when a contact has just opened
      if (a.xr[kk] != 0.0) a.xr[kk] = 0.0;
      if constexpr (Freeze) {
        if (fv->full) fv->fref_x[kk] = fv->fref_z[kk] = 0.0;
      }
      continue;
    }
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / r;
    const double nx = dx * inv_r, nz = dz * inv_r;
    const double delta = rsum - r;
    const double r_eff = a.reff[kk];
    const detail::PairResult c =
        detail::contact(law, nx, nz, delta, r_eff, a.meff[kk], a.vx[i] - a.vx[j], a.vz[i] - a.vz[j],
                        ri * a.w[i] + a.rad[j] * a.w[j], a.w[i] - a.w[j], dt, a.xt[kk], a.xr[kk]);
    if constexpr (Freeze) freeze_contact(*fv, a, kk, i, j, frozen_i, frozen_j, c.fx, c.fz);
    fxi += c.fx;
    fzi += c.fz;
    a.fx[j] -= c.fx;
    a.fz[j] -= c.fz;
    tqi += -(ri - 0.5 * delta) * c.ft + r_eff * c.froll;
    a.tq[j] += -(a.rad[j] - 0.5 * delta) * c.ft - r_eff * c.froll;
    ++a.contacts;
    a.max_overlap = std::max(a.max_overlap, delta);
  }
  a.fx[i] += fxi;
  a.fz[i] += fzi;
  a.tq[i] += tqi;
}

// The spring s of a pair, cleared (to +0.0) when it has just opened and s != 0.0, as scalar_row's
// branch does (a -0.0 stays), by masks on the bits so that the gather has no branch per pair.
inline double cleared(double s, bool opened) {
  std::uint64_t bits;
  std::memcpy(&bits, &s, sizeof bits);
  const std::uint64_t open = 0 - static_cast<std::uint64_t>(opened);
  const std::uint64_t zero = 0 - static_cast<std::uint64_t>((bits << 1) == 0);
  bits &= ~open | zero;
  std::memcpy(&s, &bits, sizeof s);
  return s;
}

// Rows [i0, i1) (at most ContactBatch::kCapacity slots): the touching pairs into the batch, in list
// order, without a branch per pair; the springs of evaluated pairs that do not touch are cleared as in
// scalar_row (a -0.0 spring stays), and at a full step their references. Returns the contacts.
template <bool Freeze>
int gather_touching(PairArrays& a, const FreezeView* fv, std::size_t i0, std::size_t i1, detail::ContactBatch& b) {
  int m = 0;
  const bool full = Freeze && fv->full;
  for (std::size_t i = i0; i < i1; ++i) {
    const double xi = a.x[i], zi = a.z[i], ri = a.rad[i];
    const bool frozen_i = Freeze && fv->frozen[i] != 0;
    for (int k = a.start[i]; k < a.start[i + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const auto j = static_cast<std::size_t>(a.nb[kk]);
      const bool active = !(Freeze && frozen_i && fv->frozen[j] != 0 && !full);
      const double dx = xi - a.x[j], dz = zi - a.z[j];
      const double rsum = ri + a.rad[j];
      const double r2 = dx * dx + dz * dz;
      const bool touch = !(r2 >= rsum * rsum);
      const bool opened = active && !touch;
      a.xt[kk] = cleared(a.xt[kk], opened);
      a.xr[kk] = cleared(a.xr[kk], opened);
      if constexpr (Freeze) {
        if (full) {
          fv->fref_x[kk] = touch ? fv->fref_x[kk] : 0.0;
          fv->fref_z[kk] = touch ? fv->fref_z[kk] : 0.0;
        }
      }
      b.slot[static_cast<std::size_t>(m)] = k;
      b.row[static_cast<std::size_t>(m)] = static_cast<int>(i);
      b.partner[static_cast<std::size_t>(m)] = static_cast<int>(j);
      m += active && touch ? 1 : 0;
    }
  }
  return m;
}

// The inputs of the batch's m contacts, as scalar_row forms them.
void fill_batch(const PairArrays& a, detail::ContactBatch& b, int m) {
  for (std::size_t c = 0; c < static_cast<std::size_t>(m); ++c) {
    const auto kk = static_cast<std::size_t>(b.slot[c]);
    const auto i = static_cast<std::size_t>(b.row[c]), j = static_cast<std::size_t>(b.partner[c]);
    const double dx = a.x[i] - a.x[j], dz = a.z[i] - a.z[j];
    b.dx[c] = dx;
    b.dz[c] = dz;
    b.r2[c] = dx * dx + dz * dz;
    b.rsum[c] = a.rad[i] + a.rad[j];
    b.r_eff[c] = a.reff[kk];
    b.m_eff[c] = a.meff[kk];
    b.dvx[c] = a.vx[i] - a.vx[j];
    b.dvz[c] = a.vz[i] - a.vz[j];
    b.wsum[c] = a.rad[i] * a.w[i] + a.rad[j] * a.w[j];
    b.ri[c] = a.rad[i];
    b.rj[c] = a.rad[j];
    b.xi_t[c] = a.xt[kk];
  }
}

// The batch's results into the springs, the wake checks and the forces, in scalar_row's order.
template <bool Freeze>
void scatter_batch(PairArrays& a, const FreezeView* fv, std::size_t i0, std::size_t i1, const detail::ContactBatch& b,
                   int m) {
  std::size_t c = 0;
  const auto mm = static_cast<std::size_t>(m);
  for (std::size_t i = i0; i < i1; ++i) {
    double fxi = 0.0, fzi = 0.0, tqi = 0.0;
    const bool frozen_i = Freeze && fv->frozen[i] != 0;
    for (; c < mm && static_cast<std::size_t>(b.row[c]) == i; ++c) {
      const auto kk = static_cast<std::size_t>(b.slot[c]);
      const auto j = static_cast<std::size_t>(b.partner[c]);
      a.xt[kk] = b.xi_t[c];
      const double cfx = b.fx[c], cfz = b.fz[c];
      if constexpr (Freeze) freeze_contact(*fv, a, kk, i, j, frozen_i, fv->frozen[j] != 0, cfx, cfz);
      fxi += cfx;
      fzi += cfz;
      a.fx[j] -= cfx;
      a.fz[j] -= cfz;
      tqi += b.tq_i[c];
      a.tq[j] += b.tq_j[c];
      ++a.contacts;
      a.max_overlap = std::max(a.max_overlap, b.delta[c]);
    }
    a.fx[i] += fxi;
    a.fz[i] += fzi;
    a.tq[i] += tqi;
  }
}

// The pair loop by blocks of rows: touching pairs gathered, the law in lanes, the results added in
// the order of scalar_row (the contact law reads no force, so only the sums' order matters). A row
// longer than the batch takes scalar_row.
template <bool Freeze>
PairForceStats batch_loop(const ContactLaw& law, double dt, PairArrays& a, const FreezeView* fv, std::size_t n,
                          int lanes) {
  auto batch = std::make_unique<detail::ContactBatch>();
  constexpr int cap = detail::ContactBatch::kCapacity;
  std::size_t i0 = 0;
  while (i0 < n) {
    std::size_t i1 = i0;
    while (i1 < n && a.start[i1 + 1] - a.start[i0] <= cap) ++i1;
    if (i1 == i0) {  // one row longer than the batch
      scalar_row<Freeze>(law, dt, a, fv, i0);
      ++i0;
      continue;
    }
    const int m = gather_touching<Freeze>(a, fv, i0, i1, *batch);
    fill_batch(a, *batch, m);
    detail::evaluate_batch(law, dt, *batch, m, lanes);
    scatter_batch<Freeze>(a, fv, i0, i1, *batch, m);
    i0 = i1;
  }
  return {a.contacts, a.max_overlap};
}

template <bool Freeze>
PairForceStats pair_loop(const ContactLaw& law, NeighborList& list, double dt, Particles& p, const FreezeView* fv,
                         int lanes) {
  PairArrays a = pair_arrays(list, p);
  const std::size_t n = p.size();
  if (lanes != 1 && detail::lanes_support(law)) {
    return batch_loop<Freeze>(law, dt, a, fv, n, lanes <= 0 ? detail::lanes_available() : lanes);
  }
  for (std::size_t i = 0; i < n; ++i) scalar_row<Freeze>(law, dt, a, fv, i);
  return {a.contacts, a.max_overlap};
}

}  // namespace

PairForceStats add_pair_forces(const ContactLaw& law, NeighborList& list, double dt, Particles& p, int lanes) {
  return pair_loop<false>(law, list, dt, p, nullptr, lanes);
}

PairForceStats add_pair_forces(const ContactLaw& law, NeighborList& list, double dt, Particles& p, const FreezeView& view,
                               int lanes) {
  return pair_loop<true>(law, list, dt, p, &view, lanes);
}

}  // namespace drft::dem
