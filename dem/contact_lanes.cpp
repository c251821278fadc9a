#include <cmath>
#include <cstring>

#include "contact_batch.hpp"
#include "pair_kernel.hpp"

namespace drft::dem::detail {

namespace {

// The constants of a law the lanes handle (lanes_support).
struct LaneLaw {
  double normal_coef, damp_coef, tangential_coef, tangential_damping_ratio, friction;
  bool limit_damping;
};

LaneLaw lane_law(const ContactLaw& law) {
  return {law.normal_coef, law.damp_coef, law.tangential_coef, law.params.tangential_damping_ratio,
          law.params.friction, law.params.limit_damping};
}

// One contact at a time: the pair loop's geometry and detail::contact.
void evaluate_one(const ContactLaw& law, double dt, ContactBatch& b, int c) {
  const double r = std::sqrt(b.r2[c]);
  const double inv_r = 1.0 / r;
  const double nx = b.dx[c] * inv_r, nz = b.dz[c] * inv_r;
  const double delta = b.rsum[c] - r;
  const double r_eff = b.r_eff[c];
  double xr = 0.0;
  const PairResult p = contact(law, nx, nz, delta, r_eff, b.m_eff[c], b.dvx[c], b.dvz[c], b.wsum[c], 0.0, dt,
                               b.xi_t[c], xr);
  b.fx[c] = p.fx;
  b.fz[c] = p.fz;
  b.tq_i[c] = -(b.ri[c] - 0.5 * delta) * p.ft + r_eff * p.froll;
  b.tq_j[c] = -(b.rj[c] - 0.5 * delta) * p.ft - r_eff * p.froll;
  b.delta[c] = delta;
}

}  // namespace

#if defined(__x86_64__) && defined(__SSE2__) && !defined(__clang__)
#define DRFT_CONTACT_LANES 1
namespace lanes2 {
namespace {
typedef double V __attribute__((vector_size(16)));
inline V lane_sqrt(V x) { return __builtin_ia32_sqrtpd(x); }
#include "contact_lanes_impl.hpp"
}  // namespace
}  // namespace lanes2
#pragma GCC push_options
#pragma GCC target("avx")
namespace lanes4 {
namespace {
typedef double V __attribute__((vector_size(32)));
inline V lane_sqrt(V x) { return __builtin_ia32_sqrtpd256(x); }
#include "contact_lanes_impl.hpp"
}  // namespace
void groups(const LaneLaw& law, double dt, ContactBatch& b, int m) { contact_groups<V>(law, dt, b, m); }
}  // namespace lanes4
#pragma GCC pop_options
#endif

bool lanes_support(const ContactLaw& law) {
  const ContactParams& p = law.params;
  const bool tsuji = p.damping == DampingModel::Tsuji || p.damping == DampingModel::TsujiLegacy ||
                     p.damping == DampingModel::CoeffRestitution;
  return p.normal == NormalModel::HertzMaterial && tsuji && p.tangential == TangentialModel::Mindlin &&
         p.rolling == RollingModel::None;
}

int lanes_available() {
#if defined(DRFT_CONTACT_LANES)
  if (__builtin_cpu_supports("avx")) return 4;
  return 2;
#else
  return 1;
#endif
}

void evaluate_batch(const ContactLaw& law, double dt, ContactBatch& b, int m, int lanes) {
#if defined(DRFT_CONTACT_LANES)
  if (lanes >= 2 && m > 0 && lanes_support(law)) {
    const int w = lanes >= 4 && lanes_available() >= 4 ? 4 : 2;
    for (int c = m; c % w != 0; ++c) {  // the last group's spare lanes: copies of the first contact
      for (auto* col : {&b.dx, &b.dz, &b.r2, &b.rsum, &b.r_eff, &b.m_eff, &b.dvx, &b.dvz, &b.wsum, &b.ri, &b.rj, &b.xi_t}) {
        (*col)[static_cast<std::size_t>(c)] = (*col)[0];
      }
    }
    if (w == 4) {
      lanes4::groups(lane_law(law), dt, b, m);
    } else {
      lanes2::contact_groups<lanes2::V>(lane_law(law), dt, b, m);
    }
    return;
  }
#endif
  for (int c = 0; c < m; ++c) evaluate_one(law, dt, b, c);
}

}  // namespace drft::dem::detail
