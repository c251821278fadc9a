#include "drft/solver/force_model.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <gsl/gsl_integration.h>


#include "drft/common/error.hpp"
#include "drft/common/gsl_errors.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/medium.hpp"
#include "arc_order.hpp"
#include "dual.hpp"
#include "fast_trig.hpp"

namespace drft {
namespace {

constexpr double kTwoPi = 2.0 * kPi;
using detail::Dual;
using detail::value;
using Dual5 = Dual<5>;  // derivatives with respect to z, phi, vx, vz, omega

// C1 step from 0 (v_n <= -v_reg) to 1 (v_n >= v_reg); w(v) + w(-v) = 1.
template <class T>
T leading_weight(const T& vn, double v_reg) {
  if (v_reg <= 0) return vn > 0 ? T(1.0) : T(0.0);
  const T u = (vn + v_reg) / (2.0 * v_reg);
  if (u <= 0) return T(0.0);
  if (u >= 1) return T(1.0);
  return u * u * (3.0 - 2.0 * u);
}

// C1 ramp of the rate-independent term: u(2 - u) for u = |v_p|/v_reg < 1, else exactly 1.
template <class T>
T speed_ramp(const T& speed, double v_reg) {
  if (v_reg <= 0 || speed >= v_reg) return T(1.0);
  const T u = speed / v_reg;
  return u * (2.0 - u);
}

// sin and cos of a node offset: without a library call for doubles (fast_trig.hpp).
inline void sincos_of(double x, double& s, double& c) { detail::fast_sincos(x, s, c); }
template <int N>
void sincos_of(const Dual<N>& x, Dual<N>& s, Dual<N>& c) {
  s = sin(x);
  c = cos(x);
}

template <class T>
struct Arc {
  T lo, hi;  // radians, hi > lo
};

// Pieces of the circular intersection of arc p with the submerged arc s.
template <class T>
int intersect(const Arc<T>& s, const Arc<T>& p, Arc<T> out[3]) {
  using std::max;
  using std::min;
  int n = 0;
  for (int k = -1; k <= 1; ++k) {
    const T lo = max(s.lo, p.lo + kTwoPi * k);
    const T hi = min(s.hi, p.hi + kTwoPi * k);
    if (hi > lo) out[n++] = {lo, hi};
  }
  return n;
}

// The Li-frame angles of rft.hpp (li_angles) for any scalar type, with one reciprocal.
template <class T>
struct Li {
  double s;
  T c2b, s2b, cg, sg;
};
template <class T>
Li<T> li_angles_of(const T& nx, const T& nz, const T& vx, const T& vz, const T& speed) {
  const double s = vx > 0 ? 1.0 : (vx < 0 ? -1.0 : (nx < 0 ? -1.0 : 1.0));
  Li<T> a{s, nz * nz - nx * nx, 2.0 * s * nx * nz, T(1.0), T(0.0)};
  if (speed > 0) {
    const T inv = 1.0 / speed;
    a.cg = (vx < 0 ? -vx : vx) * inv;
    a.sg = vz * inv;
  }
  return a;
}

template <class T>
struct AlphaOf {
  T x, z;
};
template <class T>
T fold(const std::array<double, 9>& k, const Li<T>& a) {
  return k[0] + k[1] * a.c2b + k[2] * a.s2b + a.cg * (k[3] + k[4] * a.c2b + k[5] * a.s2b) +
         a.sg * (k[6] + k[7] * a.c2b + k[8] * a.s2b);
}
// alpha0 of the model at the angles: the Fourier polynomial, or the table (with its slopes for duals).
[[gnu::always_inline]] inline AlphaOf<double> alpha_at(const AlphaModel& m, const Li<double>& a) {
  const AlphaPair p = m.eval_unit(a.c2b, a.s2b, a.cg, a.sg);
  return {p.x, p.z};
}
Dual5 along(double v, double d_beta, double d_gamma, const Dual5& beta, const Dual5& gamma) {
  Dual5 r(v);
  for (int i = 0; i < 5; ++i) r.d[i] = d_beta * beta.d[i] + d_gamma * gamma.d[i];
  return r;
}
AlphaOf<Dual5> alpha_at(const AlphaModel& m, const Li<Dual5>& a) {
  if (m.kind() == AlphaKind::Fourier) return {fold(m.poly_x(), a), fold(m.poly_z(), a)};
  const Dual5 beta = 0.5 * atan2(a.s2b, a.c2b), gamma = atan2(a.sg, a.cg);
  const AlphaTable::Gradient g = m.table_data()->eval_gradient(beta.v, gamma.v);
  return {along(g.value.x, g.d_beta.x, g.d_gamma.x, beta, gamma),
          along(g.value.z, g.d_beta.z, g.d_gamma.z, beta, gamma)};
}

// Traction of one element: quasi-static (RFT) force f and inertial force i. n: outward normal;
// v: element velocity; depth: element depth (/R) >= 0; len: element length (/R).
template <class T>
struct ElementLoad {
  T fx, fz;  // quasi-static (RFT) force
  T ix, iz;  // inertial force
};

// leading: the element is known to lead (v_n >= v_reg, weight 1). Inlined into the node loop.
template <class T>
[[gnu::always_inline]] inline ElementLoad<T> element_load(const ScaledMedium& med, double v_reg, const T& nx, const T& nz, const T& vx,
                            const T& vz, const T& depth, const T& len, bool leading = false) {
  using std::sqrt;
  const T vn = vx * nx + vz * nz;
  const T w = leading ? T(1.0) : leading_weight(vn, v_reg);
  ElementLoad<T> out{T(0.0), T(0.0), T(0.0), T(0.0)};
  if (w == 0.0) return out;
  const T speed = sqrt(vx * vx + vz * vz);
  const T ramp = speed_ramp(speed, v_reg);
  if (ramp > 0 && depth > 0) {
    const Li<T> a = li_angles_of(nx, nz, vx, vz, speed);
    const AlphaOf<T> al = alpha_at(med.alpha, a);
    const T k = w * ramp * med.alpha_scale * depth * len;
    out.fx = -a.s * al.x * k;
    out.fz = -al.z * k;
  }
  if (vn > 0 && med.pi_i > 0) {
    using std::pow;
    T k = w * med.pi_i * vn * vn * len;
    if (med.lambda_exponent != 0.0) k = k * pow(vn * med.inv_lambda_reference, -med.lambda_exponent);
    out.ix = -k * nx;
    out.iz = -k * nz;
  }
  return out;
}

#if defined(__GNUC__)
#define DRFT_NODE_LANES 1
struct NodeContext {
  double z, vx, vz, omega;  // the state
  double v_reg, alpha_scale, pi_i;
  const double* kx;  // folded Fourier coefficients of alpha_x, alpha_z (9 each)
  const double* kz;
  bool leading;  // every node has weight 1
};

namespace lanes2 {
typedef double V __attribute__((vector_size(16)));
#if defined(__SSE2__)
inline V lane_sqrt(V x) { return __builtin_ia32_sqrtpd(x); }
#else
inline V lane_sqrt(V x) {
  for (int j = 0; j < 2; ++j) x[j] = std::sqrt(x[j]);
  return x;
}
#endif
#include "node_lanes.hpp"
void rule(const NodeContext& k, double cm, double sm, double hw, const GaussRule& g, double* sums) {
  rule_loads<V, 2>(k, cm, sm, hw, g.lane_x.data(), g.lane_sign.data(), g.lane_w.data(), g.lane_nodes, sums);
}
}  // namespace lanes2
#if (defined(__x86_64__) || defined(__i386__)) && !defined(__clang__)
#define DRFT_NODE_LANES_AVX 1
#pragma GCC push_options
#pragma GCC target("avx")
namespace lanes4 {
typedef double V __attribute__((vector_size(32)));
inline V lane_sqrt(V x) { return __builtin_ia32_sqrtpd256(x); }
#include "node_lanes.hpp"
void rule(const NodeContext& k, double cm, double sm, double hw, const GaussRule& g, double* sums) {
  rule_loads<V, 4>(k, cm, sm, hw, g.lane_x.data(), g.lane_sign.data(), g.lane_w.data(), g.lane_nodes, sums);
}
}  // namespace lanes4
#pragma GCC pop_options
#endif
#endif

// Lanes for the double kernel: 4 where the processor has AVX, 2 (SSE2 or generic vectors), 1 = one
// node at a time (add_node).
int node_lanes_available() {
#if defined(DRFT_NODE_LANES_AVX)
  if (__builtin_cpu_supports("avx")) return 4;
#endif
#if defined(DRFT_NODE_LANES)
  return 2;
#else
  return 1;
#endif
}

}  // namespace

// The force sums of arc and polygon mode for a scalar type T (double, or Dual5 for the Jacobian).
template <class T>
struct DrftForceModel::Kernel {
  struct State {
    T z, phi, vx, vz, omega;
  };
  struct Load {
    T fx{0.0}, fz{0.0}, torque{0.0};
  };
  const DrftForceModel& m;

  Load arc(const State& s) const;
  // transition: a thin transition piece (its rule); leading: every point of the part leads.
  // One submerged part of a piece, split at the kinks inside it where that needs fewer points.
  void integrate_part(const State& s, const Arc<T>& part, const T& psi_v, const detail::ArcFeatures& features,
                      bool transition, bool leading, Load& r) const;
  void integrate_arc(const State& s, const Arc<T>& part, const GaussRule& rule, bool leading, Load& r) const;
  void add_node(const State& s, const T& c, const T& sn, const T& len, bool leading, Load& r) const;
  // Every node of a rule on a piece of centre (cm, sm) and half-width hw, m.lanes_ nodes at a time in
  // SIMD lanes (node_lanes.hpp; doubles with the Fourier alpha), positions included: the same nodes and
  // loads as integrate_arc and add_node, added in the same order, so the same sums bit for bit.
  void add_rule_in_lanes(const State& s, double cm, double sm, double hw, const GaussRule& rule, bool leading,
                         Load& r) const;
  Load polygon(const State& s) const;
  void add_segment(const State& s, T ax, T az, T bx, T bz, const T& nx, const T& nz, Load& r) const;
};

template <class T>
typename DrftForceModel::Kernel<T>::Load DrftForceModel::Kernel<T>::arc(const State& s) const {
  using std::acos;
  using std::atan2;
  using std::sqrt;
  // Submerged arc: depth z + sin(psi) > 0, centred on psi = pi/2 (straight down).
  const T half = s.z >= 1.0 ? T(kPi) : acos(-s.z);
  const Arc<T> submerged{kPi / 2 - half, kPi / 2 + half};

  // Leading pieces around the centre-velocity direction psi_v (v.n = |v_c| cos(psi - psi_v)).
  const T vc = sqrt(s.vx * s.vx + s.vz * s.vz);
  const double v_reg = m.opt_.v_reg;
  Arc<T> pieces[3];
  int n_pieces = 0;
  const T psi_v = vc > 0 ? atan2(s.vz, s.vx) : T(kPi / 2);
  if (v_reg <= 0) {
    if (vc == 0.0) return {};
    pieces[n_pieces++] = {psi_v - kPi / 2, psi_v + kPi / 2};
  } else if (vc > v_reg) {
    const T a_in = acos(v_reg / vc);  // beyond: fully leading
    const T a_out = kPi - a_in;       // beyond: fully trailing
    pieces[n_pieces++] = {psi_v - a_in, psi_v + a_in};
    pieces[n_pieces++] = {psi_v + a_in, psi_v + a_out};
    pieces[n_pieces++] = {psi_v - a_out, psi_v - a_in};
  } else {
    pieces[n_pieces++] = {psi_v - kPi, psi_v + kPi};  // all in the smooth transition
  }

  Load r;
  const detail::ArcFeatures features =
      detail::arc_features(value(s.vx), value(s.vz), value(s.omega), value(psi_v), v_reg, m.med_.pi_i > 0);
  const bool first_leads = v_reg <= 0 || vc > v_reg;  // piece 0 is the fully leading one
  for (int p = 0; p < n_pieces; ++p) {
    Arc<T> parts[3];
    const int n_parts = intersect(submerged, pieces[p], parts);
    for (int q = 0; q < n_parts; ++q) {
      integrate_part(s, parts[q], psi_v, features, p > 0, p == 0 && first_leads, r);  // pieces 1, 2: transitions
    }
  }
  return r;
}

template <class T>
void DrftForceModel::Kernel<T>::integrate_part(const State& s, const Arc<T>& part, const T& psi_v,
                                               const detail::ArcFeatures& features, bool transition, bool leading,
                                               Load& r) const {
  const int full = std::max(1, transition ? m.opt_.transition_order : m.opt_.order);
  const auto rule = [&](int n) -> const GaussRule& { return m.rules_[static_cast<std::size_t>(n)]; };
  if (!m.opt_.adaptive_order) {
    integrate_arc(s, part, rule(full), leading, r);
    return;
  }
  const double* hw_max = m.entire_half_width_.data();
  const double* rho_min = m.pole_rho_.data();
  const double lo = value(part.lo), hi = value(part.hi);
  int k = 0, n_lo = 0, n_hi = 0;
  double turns = 0;
  // A transition piece holds the kink of the inertial term at v_n = 0 in its middle: split there, each
  // side is smooth. Its integrand is the cubic leading weight times v_n^2 (degree 5 across the side)
  // or times the depth, so at least 3 points, and one point of each side's rule is kept for that
  // polynomial: the bound of the smooth part is the one of n - 1 points (split_half_width_).
  if (transition && detail::split_order(features, m.split_half_width_.data(), rho_min, lo, hi, 3, full, k, turns,
                                        n_lo, n_hi) &&
      n_lo + n_hi <= full) {
    // The cut moves with psi_v (the same value as the kink's), so the Jacobian sees it move.
    const T cut = (psi_v + (k == 0 ? kPi / 2 : -kPi / 2)) + kTwoPi * turns;
    integrate_arc(s, {part.lo, cut}, rule(n_lo), leading, r);
    integrate_arc(s, {cut, part.hi}, rule(n_hi), leading, r);
    return;
  }
  // At least degree 5 (main piece) or 7 (transitions: the cubic leading weight times the depth and
  // v_n^2 terms) integrated exactly.
  integrate_arc(s, part, rule(detail::piece_order(features, hw_max, rho_min, lo, hi, transition ? 4 : 3, full)),
                leading, r);
}

template <class T>
void DrftForceModel::Kernel<T>::integrate_arc(const State& s, const Arc<T>& part, const GaussRule& rule, bool leading,
                                              Load& r) const {
  const T mid = 0.5 * (part.lo + part.hi), hw = 0.5 * (part.hi - part.lo);
  T cm, sm;
  sincos_of(mid, sm, cm);  // |mid| < 3 pi
  if constexpr (std::is_same_v<T, double>) {
    if (m.lanes_ > 1) {
      add_rule_in_lanes(s, cm, sm, hw, rule, leading, r);
      return;
    }
  }
  if (rule.w_centre > 0) add_node(s, cm, sm, hw * rule.w_centre, leading, r);
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    // psi = mid +- hw x_i by angle addition: one sincos per symmetric pair.
    T co, so;
    sincos_of(hw * rule.x[i], so, co);
    const T len = hw * rule.w[i];
    add_node(s, cm * co - sm * so, sm * co + cm * so, len, leading, r);
    add_node(s, cm * co + sm * so, sm * co - cm * so, len, leading, r);
  }
}

template <class T>
void DrftForceModel::Kernel<T>::add_node(const State& s, const T& c, const T& sn, const T& len, bool leading,
                                         Load& r) const {
  const T depth = s.z + sn;
  if (depth <= 0) return;
  const T vx = s.vx - s.omega * sn, vz = s.vz + s.omega * c;
  const ElementLoad<T> e = element_load(m.med_, m.opt_.v_reg, c, sn, vx, vz, depth, len, leading);
  const T fx = e.fx + e.ix, fz = e.fz + e.iz;
  r.fx += fx;
  r.fz += fz;
  r.torque += c * fz - sn * fx;
}

template <class T>
void DrftForceModel::Kernel<T>::add_rule_in_lanes(const State& s, double cm, double sm, double hw, const GaussRule& rule,
                                                  bool leading, Load& r) const {
#if defined(DRFT_NODE_LANES)
  const NodeContext k{value(s.z), value(s.vx), value(s.vz), value(s.omega), m.opt_.v_reg, m.med_.alpha_scale, m.med_.pi_i,
                      m.med_.alpha.poly_x().data(), m.med_.alpha.poly_z().data(), leading};
  double sums[3] = {value(r.fx), value(r.fz), value(r.torque)};
#if defined(DRFT_NODE_LANES_AVX)
  if (m.lanes_ == 4) {
    lanes4::rule(k, cm, sm, hw, rule, sums);
  } else {
    lanes2::rule(k, cm, sm, hw, rule, sums);
  }
#else
  lanes2::rule(k, cm, sm, hw, rule, sums);
#endif
  r.fx = T(sums[0]);
  r.fz = T(sums[1]);
  r.torque = T(sums[2]);
#else
  (void)s; (void)cm; (void)sm; (void)hw; (void)rule; (void)leading; (void)r;
#endif
}

template <class T>
typename DrftForceModel::Kernel<T>::Load DrftForceModel::Kernel<T>::polygon(const State& s) const {
  using std::cos;
  using std::sin;
  // Vertex k at phi + k dpsi and the normal of side k at phi + (k + 1/2) dpsi, by angle addition
  // from one sincos of phi and the rotations tabulated at construction.
  const std::size_t n = m.polygon_c_.size() / 2;
  const T cp = cos(s.phi), sp = sin(s.phi);
  auto at = [&](std::size_t j, T& x, T& z) {
    x = cp * m.polygon_c_[j] - sp * m.polygon_s_[j];
    z = sp * m.polygon_c_[j] + cp * m.polygon_s_[j];
  };
  Load r;
  T ax, az, bx, bz, nx, nz;
  at(0, ax, az);
  for (std::size_t k = 0; k < n; ++k) {
    at(2 * k + 1, nx, nz);
    at(k + 1 < n ? 2 * k + 2 : 0, bx, bz);
    add_segment(s, ax, az, bx, bz, nx, nz, r);
    ax = bx;
    az = bz;
  }
  return r;
}

template <class T>
void DrftForceModel::Kernel<T>::add_segment(const State& s, T ax, T az, T bx, T bz, const T& nx, const T& nz,
                                            Load& r) const {
  using std::sqrt;
  T da = s.z + az, db = s.z + bz;
  if (da <= 0 && db <= 0) return;
  // Clip to the submerged part (depth is linear along the segment; design §5.3).
  if (da <= 0 || db <= 0) {
    const T f = da / (da - db);  // crossing point P1 + f (P2 - P1)
    const T cx = ax + f * (bx - ax), cz = az + f * (bz - az);
    if (da <= 0) {
      ax = cx; az = cz; da = T(0.0);
    } else {
      bx = cx; bz = cz; db = T(0.0);
    }
  }
  const T len = sqrt((bx - ax) * (bx - ax) + (bz - az) * (bz - az));
  if (len <= 0 || da + db <= 0) return;
  const T mx = 0.5 * (ax + bx), mz = 0.5 * (az + bz);
  const T vx = s.vx - s.omega * mz, vz = s.vz + s.omega * mx;
  // RFT load with depth averaged over the kept part, acting at the trapezoid centroid.
  const ElementLoad<T> e = element_load(m.med_, m.opt_.v_reg, nx, nz, vx, vz, 0.5 * (da + db), len);
  const T sbar = (da + 2.0 * db) / (3.0 * (da + db));  // fraction of the way from a to b
  const T qx = ax + sbar * (bx - ax), qz = az + sbar * (bz - az);
  r.fx += e.fx + e.ix;
  r.fz += e.fz + e.iz;
  r.torque += (qx * e.fz - qz * e.fx) + (mx * e.iz - mz * e.ix);
}

ScaledMedium scale_medium(const Medium& medium, const Projectile& p) {
  ScaledMedium s;
  s.alpha = medium.alpha;
  const double r2m = p.radius_m * p.radius_m / p.mass_per_length_kgpm;
  s.alpha_scale = r2m;
  s.pi_i = medium.lambda * medium.bulk_density_kgpm3 * r2m;
  s.lambda_exponent = medium.lambda_exponent;
  s.inv_lambda_reference = 1.0 / medium.lambda_reference_froude;
  s.inv_inertia = 1.0 / p.inertia_factor;
  return s;
}

void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  if (n < 1) throw NumericsError("Gauss-Legendre order must be >= 1");
  use_gsl_error_codes();
  gsl_integration_glfixed_table* t = gsl_integration_glfixed_table_alloc(static_cast<std::size_t>(n));
  if (!t) throw NumericsError("Gauss-Legendre table allocation failed");
  nodes.resize(n);
  weights.resize(n);
  for (int i = 0; i < n; ++i) gsl_integration_glfixed_point(-1.0, 1.0, i, &nodes[i], &weights[i], t);
  gsl_integration_glfixed_table_free(t);
}

GaussRule GaussRule::make(int order) {
  std::vector<double> nodes, weights;
  gauss_legendre(std::max(1, order), nodes, weights);
  GaussRule r;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (std::fabs(nodes[i]) < 1e-15) {
      r.w_centre = weights[i];
    } else if (nodes[i] > 0) {
      r.x.push_back(nodes[i]);
      r.w.push_back(weights[i]);
    }
  }
  auto lane_node = [&r](double x, double sign, double w) {
    r.lane_x.push_back(x);
    r.lane_sign.push_back(sign);
    r.lane_w.push_back(w);
  };
  if (r.w_centre > 0) lane_node(0.0, 1.0, r.w_centre);
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    lane_node(r.x[i], 1.0, r.w[i]);
    lane_node(r.x[i], -1.0, r.w[i]);
  }
  r.lane_nodes = static_cast<int>(r.lane_x.size());
  while (r.lane_x.size() % 4 != 0) lane_node(r.lane_x.back(), r.lane_sign.back(), r.lane_w.back());
  return r;
}

DrftForceModel::DrftForceModel(ScaledMedium medium, ForceModelOptions options)
    : med_(std::move(medium)), opt_(options) {
  // The lanes evaluate the constant-lambda traction; a speed-dependent lambda takes the scalar nodes.
  lanes_ = opt_.mode == IntegrationMode::Arc && med_.alpha.kind() == AlphaKind::Fourier && med_.lambda_exponent == 0.0
               ? std::min(opt_.node_lanes >= 4 ? 4 : (opt_.node_lanes >= 2 ? 2 : 1), node_lanes_available())
               : 1;
  const int n_max = std::max({1, opt_.order, opt_.transition_order});
  rules_.reserve(static_cast<std::size_t>(n_max) + 1);
  rules_.emplace_back();  // no 0-point rule
  for (int n = 1; n <= n_max; ++n) rules_.push_back(GaussRule::make(n));
  entire_half_width_ = detail::entire_half_widths(n_max);
  pole_rho_ = detail::pole_rho_minima(n_max);
  split_half_width_.assign(entire_half_width_.size(), 0.0);
  for (std::size_t n = 1; n < split_half_width_.size(); ++n) split_half_width_[n] = entire_half_width_[n - 1];
  const int sides = std::max(3, opt_.segments);
  for (int j = 0; j < 2 * sides; ++j) {
    const double a = kPi * j / sides;  // vertices at even j, side normals at odd j
    polygon_c_.push_back(std::cos(a));
    polygon_s_.push_back(std::sin(a));
  }
}

namespace {

// The mirror image x -> -x: odd components (x, phi, vx, omega) negated, signed zeros included.
ScaledState mirrored(const ScaledState& s) {
  ScaledState m = s;
  m.x = -s.x;
  m.vx = -s.vx;
  m.omega = -s.omega;
  m.phi = -s.phi;
  return m;
}

}  // namespace

Resultant DrftForceModel::resultant(const ScaledState& s) const {
  if (s.z + 1.0 <= 0.0) return {};  // not touching the surface
  // Evaluate in the canonical frame moving toward +x and mirror back, so that the
  // force is exactly (bitwise) mirror-symmetric: x -> -x, vx -> -vx, omega -> -omega,
  // phi -> -phi (the polygon's vertex set is mirror-symmetric for even N).
  const bool mirror = std::signbit(s.vx);
  const ScaledState c = mirror ? mirrored(s) : s;
  const Kernel<double> k{*this};
  const Kernel<double>::State ks{c.z, c.phi, c.vx, c.vz, c.omega};
  const auto l = opt_.mode == IntegrationMode::Arc ? k.arc(ks) : k.polygon(ks);
  return {mirror ? -l.fx : l.fx, l.fz, mirror ? -l.torque : l.torque};
}

ResultantJacobian DrftForceModel::jacobian(const ScaledState& s) const {
  ResultantJacobian out;
  if (s.z + 1.0 <= 0.0) return out;
  const bool mirror = std::signbit(s.vx);
  const ScaledState c = mirror ? mirrored(s) : s;
  const Kernel<Dual5> k{*this};
  const Kernel<Dual5>::State ks{Dual5::variable(c.z, 0), Dual5::variable(c.phi, 1), Dual5::variable(c.vx, 2),
                                Dual5::variable(c.vz, 3), Dual5::variable(c.omega, 4)};
  const auto l = opt_.mode == IntegrationMode::Arc ? k.arc(ks) : k.polygon(ks);
  // Mirrored back: rows fx, torque and columns phi, vx, omega are odd.
  const double row_sign[3] = {mirror ? -1.0 : 1.0, 1.0, mirror ? -1.0 : 1.0};
  const double col_sign[5] = {1.0, mirror ? -1.0 : 1.0, mirror ? -1.0 : 1.0, 1.0, mirror ? -1.0 : 1.0};
  const Dual5* rows[3] = {&l.fx, &l.fz, &l.torque};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 5; ++j) out.d[i][j] = row_sign[i] * col_sign[j] * rows[i]->d[j];
  }
  out.value = {row_sign[0] * l.fx.v, l.fz.v, row_sign[2] * l.torque.v};
  return out;
}

}  // namespace drft
