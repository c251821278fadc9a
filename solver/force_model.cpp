#include "drft/solver/force_model.hpp"

#include <algorithm>
#include <cmath>

#include <gsl/gsl_integration.h>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/medium.hpp"

namespace drft {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

// C1 step from 0 (v_n <= -v_reg) to 1 (v_n >= v_reg); w(v) + w(-v) = 1.
inline double leading_weight(double vn, double v_reg) {
  if (v_reg <= 0) return vn > 0 ? 1.0 : 0.0;
  const double u = (vn + v_reg) / (2.0 * v_reg);
  if (u <= 0) return 0.0;
  if (u >= 1) return 1.0;
  return u * u * (3.0 - 2.0 * u);
}

// C1 ramp of the rate-independent term: u(2 - u) for u = |v_p|/v_reg < 1, else exactly 1.
inline double speed_ramp(double speed, double v_reg) {
  if (v_reg <= 0 || speed >= v_reg) return 1.0;
  const double u = speed / v_reg;
  return u * (2.0 - u);
}

struct Arc {
  double lo, hi;  // radians, hi > lo
};

// Pieces of the circular intersection of arc p with the submerged arc s.
int intersect(const Arc& s, const Arc& p, Arc out[3]) {
  int n = 0;
  for (int k = -1; k <= 1; ++k) {
    const double lo = std::max(s.lo, p.lo + kTwoPi * k);
    const double hi = std::min(s.hi, p.hi + kTwoPi * k);
    if (hi > lo) out[n++] = {lo, hi};
  }
  return n;
}

// Traction contribution of one element (unit-length weight), accumulated into r.
// r_rel: element position relative to the centre (/R); n: outward normal; v: element velocity;
// depth: element depth (/R) >= 0; len: element length (/R).
struct ElementLoad {
  double fx, fz;    // quasi-static (RFT) force
  double ix, iz;    // inertial force
};

inline ElementLoad element_load(const ScaledMedium& med, double v_reg, double nx, double nz, double vx,
                                double vz, double depth, double len) {
  const double vn = vx * nx + vz * nz;
  const double w = leading_weight(vn, v_reg);
  if (w == 0.0) return {0, 0, 0, 0};
  const double speed = std::sqrt(vx * vx + vz * vz);
  const double ramp = speed_ramp(speed, v_reg);
  ElementLoad out{0, 0, 0, 0};
  if (ramp > 0 && depth > 0) {
    const LiAngles a = li_angles(nx, nz, vx, vz, speed);
    const AlphaPair al = med.alpha.eval_unit(a.c2b, a.s2b, a.cg, a.sg);
    const double k = w * ramp * med.alpha_scale * depth * len;
    out.fx = -a.s * al.x * k;
    out.fz = -al.z * k;
  }
  if (vn > 0 && med.pi_i > 0) {
    const double k = w * med.pi_i * vn * vn * len;
    out.ix = -k * nx;
    out.iz = -k * nz;
  }
  return out;
}

}  // namespace

ScaledMedium scale_medium(const Medium& medium, const Projectile& p) {
  ScaledMedium s;
  s.alpha = medium.alpha;
  const double r2m = p.radius_m * p.radius_m / p.mass_per_length_kgpm;
  s.alpha_scale = r2m;
  s.pi_i = medium.lambda * medium.bulk_density_kgpm3 * r2m;
  s.inv_inertia = 1.0 / p.inertia_factor;
  return s;
}

void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  if (n < 1) throw NumericsError("Gauss-Legendre order must be >= 1");
  gsl_integration_glfixed_table* t = gsl_integration_glfixed_table_alloc(static_cast<std::size_t>(n));
  if (!t) throw NumericsError("Gauss-Legendre table allocation failed");
  nodes.resize(n);
  weights.resize(n);
  for (int i = 0; i < n; ++i) gsl_integration_glfixed_point(-1.0, 1.0, i, &nodes[i], &weights[i], t);
  gsl_integration_glfixed_table_free(t);
}

DrftForceModel::DrftForceModel(ScaledMedium medium, ForceModelOptions options)
    : med_(std::move(medium)), opt_(options) {
  main_rule_ = make_rule(opt_.order);
  transition_rule_ = make_rule(opt_.transition_order);
}

Resultant DrftForceModel::resultant(const ScaledState& s) const {
  if (s.z + 1.0 <= 0.0) return {};  // not touching the surface
  // Evaluate in the canonical frame moving toward +x and mirror back, so that the
  // force is exactly (bitwise) mirror-symmetric: x -> -x, vx -> -vx, omega -> -omega,
  // phi -> -phi (the polygon's vertex set is mirror-symmetric for even N).
  if (std::signbit(s.vx)) {
    ScaledState m = s;
    m.x = -s.x;
    m.vx = -s.vx;
    m.omega = -s.omega;
    m.phi = -s.phi;
    Resultant r = opt_.mode == IntegrationMode::Arc ? arc(m) : polygon(m);
    r.fx = -r.fx;
    r.torque = -r.torque;
    return r;
  }
  return opt_.mode == IntegrationMode::Arc ? arc(s) : polygon(s);
}

Resultant DrftForceModel::arc(const ScaledState& s) const {
  // Submerged arc: depth z + sin(psi) > 0, centred on psi = pi/2 (straight down).
  const double half = s.z >= 1.0 ? kPi : std::acos(-s.z);
  const Arc submerged{kPi / 2 - half, kPi / 2 + half};

  // Leading pieces around the centre-velocity direction psi_v (v.n = |v_c| cos(psi - psi_v)).
  const double vc = std::sqrt(s.vx * s.vx + s.vz * s.vz);
  const double v_reg = opt_.v_reg;
  Arc pieces[3];
  int n_pieces = 0;
  const double psi_v = vc > 0 ? std::atan2(s.vz, s.vx) : kPi / 2;
  if (v_reg <= 0) {
    if (vc == 0) return {};
    pieces[n_pieces++] = {psi_v - kPi / 2, psi_v + kPi / 2};
  } else if (vc > v_reg) {
    const double a_in = std::acos(v_reg / vc);  // beyond: fully leading
    const double a_out = kPi - a_in;            // beyond: fully trailing
    pieces[n_pieces++] = {psi_v - a_in, psi_v + a_in};
    pieces[n_pieces++] = {psi_v + a_in, psi_v + a_out};
    pieces[n_pieces++] = {psi_v - a_out, psi_v - a_in};
  } else {
    pieces[n_pieces++] = {psi_v - kPi, psi_v + kPi};  // all in the smooth transition
  }

  Resultant r;
  for (int p = 0; p < n_pieces; ++p) {
    Arc parts[3];
    const int n_parts = intersect(submerged, pieces[p], parts);
    const Rule& rule = p == 0 ? main_rule_ : transition_rule_;  // pieces 1, 2: thin transitions
    for (int q = 0; q < n_parts; ++q) integrate_arc(s, parts[q].lo, parts[q].hi, rule, r);
  }
  return r;
}

DrftForceModel::Rule DrftForceModel::make_rule(int order) {
  std::vector<double> nodes, weights;
  gauss_legendre(std::max(1, order), nodes, weights);
  Rule r;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (std::fabs(nodes[i]) < 1e-15) {
      r.w_centre = weights[i];
    } else if (nodes[i] > 0) {
      r.x.push_back(nodes[i]);
      r.w.push_back(weights[i]);
    }
  }
  return r;
}

void DrftForceModel::integrate_arc(const ScaledState& s, double lo, double hi, const Rule& rule,
                                   Resultant& r) const {
  const double mid = 0.5 * (lo + hi), hw = 0.5 * (hi - lo);
  const double cm = std::cos(mid), sm = std::sin(mid);
  auto node = [&](double c, double sn, double weight) {
    const double depth = s.z + sn;
    if (depth <= 0) return;
    const double vx = s.vx - s.omega * sn, vz = s.vz + s.omega * c;
    const ElementLoad e = element_load(med_, opt_.v_reg, c, sn, vx, vz, depth, hw * weight);
    const double fx = e.fx + e.ix, fz = e.fz + e.iz;
    r.fx += fx;
    r.fz += fz;
    r.torque += c * fz - sn * fx;
  };
  if (rule.w_centre > 0) node(cm, sm, rule.w_centre);
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    // psi = mid +- hw x_i by angle addition: one sincos per symmetric pair.
    const double off = hw * rule.x[i];
    const double co = std::cos(off), so = std::sin(off);
    node(cm * co - sm * so, sm * co + cm * so, rule.w[i]);
    node(cm * co + sm * so, sm * co - cm * so, rule.w[i]);
  }
}

Resultant DrftForceModel::polygon(const ScaledState& s) const {
  const int n = std::max(3, opt_.segments);
  const double dpsi = kTwoPi / n;
  Resultant r;
  for (int k = 0; k < n; ++k) {
    const double p1 = s.phi + dpsi * k, p2 = p1 + dpsi, pm = p1 + 0.5 * dpsi;
    double ax = std::cos(p1), az = std::sin(p1), bx = std::cos(p2), bz = std::sin(p2);
    double da = s.z + az, db = s.z + bz;
    if (da <= 0 && db <= 0) continue;
    // Clip to the submerged part (depth is linear along the segment; design §5.3).
    if (da <= 0 || db <= 0) {
      const double f = da / (da - db);  // crossing point P1 + f (P2 - P1)
      const double cx = ax + f * (bx - ax), cz = az + f * (bz - az);
      if (da <= 0) { ax = cx; az = cz; da = 0.0; } else { bx = cx; bz = cz; db = 0.0; }
    }
    const double len = std::sqrt((bx - ax) * (bx - ax) + (bz - az) * (bz - az));
    if (len <= 0 || da + db <= 0) continue;
    const double nx = std::cos(pm), nz = std::sin(pm);
    const double mx = 0.5 * (ax + bx), mz = 0.5 * (az + bz);
    const double vx = s.vx - s.omega * mz, vz = s.vz + s.omega * mx;
    // RFT load with depth averaged over the kept part, acting at the trapezoid centroid.
    const ElementLoad e = element_load(med_, opt_.v_reg, nx, nz, vx, vz, 0.5 * (da + db), len);
    const double sbar = (da + 2.0 * db) / (3.0 * (da + db));  // fraction of the way from a to b
    const double qx = ax + sbar * (bx - ax), qz = az + sbar * (bz - az);
    r.fx += e.fx + e.ix;
    r.fz += e.fz + e.iz;
    r.torque += (qx * e.fz - qz * e.fx) + (mx * e.iz - mz * e.ix);
  }
  return r;
}

}  // namespace drft
