// Private: the arc quadrature's node loads for several nodes at once, in the lanes of a GCC/Clang
// vector type (force_model.cpp). Written once, generic in the vector type V of W doubles; force_model.cpp
// includes it twice, in namespace lanes2 (2 lanes, the x86-64 baseline SSE2) and, compiled for AVX,
// in namespace lanes4 (4 lanes; used where the processor has AVX). No include guard on purpose.
//
// The node positions too: the offsets' sin and cos are fast_sincos's lane by lane. Every lane does the
// operations of the scalar node (add_node, element_load, leading_weight,
// speed_ramp, li_angles_of, AlphaModel::eval_unit for the Fourier alpha) in the same order, so each
// lane's load is the scalar load bit for bit (no FMA: neither target contracts). Comparisons follow
// the scalar branches, NaN included.

// NodeContext: the state and the medium of the nodes (force_model.cpp, defined once before both inclusions).

// Loads of the W nodes (c, sn, len) in fx, fz, tq; zero in the lanes where the scalar node adds
// nothing (above the surface, or weight 0). Returns false when no lane adds anything (then fx, fz, tq
// are not set).
template <class V>
inline bool node_loads(const NodeContext& k, const V c, const V sn, const V len, V& fx_out, V& fz_out, V& tq_out) {
  using M = decltype(V{} < V{});  // lane masks: all ones or zero
  const V zero = V{} * 0.0, one = zero + 1.0;
  const V depth = k.z + sn;
  const V vx = k.vx - k.omega * sn, vz = k.vz + k.omega * c;
  const V vn = vx * c + vz * sn;
  V w = one;
  if (!k.leading) {
    if (k.v_reg <= 0) {
      w = vn > zero ? one : zero;
    } else {
      const V u = (vn + k.v_reg) / (2.0 * k.v_reg);
      const V cubic = u * u * (3.0 - 2.0 * u);
      w = u <= zero ? zero : (u >= one ? one : cubic);
    }
  }
  const M live = ~(depth <= zero) & (w != zero);
  bool any = false;
  for (int j = 0; j < static_cast<int>(sizeof(V) / sizeof(double)); ++j) any = any || live[j] != 0;
  if (!any) return false;
  const V speed = lane_sqrt(vx * vx + vz * vz);
  V ramp = one;
  if (k.v_reg > 0) {
    const V u = speed / k.v_reg;
    ramp = speed >= k.v_reg ? one : u * (2.0 - u);
  }
  const V sign = vx > zero ? one : (vx < zero ? -one : (c < zero ? -one : one));
  const V c2b = sn * sn - c * c;
  const V s2b = 2.0 * sign * c * sn;
  const M moving = speed > zero;
  const V inv = 1.0 / (moving ? speed : one);
  const V abs_vx = vx < zero ? -vx : vx;
  const V cg = moving ? abs_vx * inv : one;
  const V sg = moving ? vz * inv : zero;
  const double* kz = k.kz;
  const double* kx = k.kx;
  const V alz = kz[0] + kz[1] * c2b + kz[2] * s2b + cg * (kz[3] + kz[4] * c2b + kz[5] * s2b) +
                sg * (kz[6] + kz[7] * c2b + kz[8] * s2b);
  const V alx = kx[0] + kx[1] * c2b + kx[2] * s2b + cg * (kx[3] + kx[4] * c2b + kx[5] * s2b) +
                sg * (kx[6] + kx[7] * c2b + kx[8] * s2b);
  const V kk = w * ramp * k.alpha_scale * depth * len;
  const M rft = (ramp > zero) & (depth > zero);
  V fx = rft ? -sign * alx * kk : zero;
  V fz = rft ? -alz * kk : zero;
  if (k.pi_i > 0) {
    const V ki = w * k.pi_i * vn * vn * len;
    const M pushing = vn > zero;
    fx = fx + (pushing ? -ki * c : zero);
    fz = fz + (pushing ? -ki * sn : zero);
  } else {
    fx = fx + zero;
    fz = fz + zero;
  }
  const V tq = c * fz - sn * fx;
  fx_out = live ? fx : zero;
  fz_out = live ? fz : zero;
  tq_out = live ? tq : zero;
  return true;
}

// sin and cos of offsets t, 0 <= t < pi, in lanes: fast_sincos (fast_trig.hpp) lane by lane, its
// operations in the same order, so the same values bit for bit (round_to_integer's copysign is the
// identity for t >= 0, and the quadrant k <= 2 is chosen by masks instead of the switch).
template <class V>
inline void offset_sincos(const V t, V& s, V& c) {
  using namespace drft::detail;
  const V k = (t * kTwoOverPi + kRoundShift) - kRoundShift;
  const V r = (t - k * kPiOver2Hi) - k * kPiOver2Lo;
  const V z = r * r;
  const V sr = r + r * z * (kSin[0] + z * (kSin[1] + z * (kSin[2] + z * (kSin[3] + z * (kSin[4] + z * kSin[5])))));
  const V cr =
      1.0 - 0.5 * z + z * z * (kCos[0] + z * (kCos[1] + z * (kCos[2] + z * (kCos[3] + z * (kCos[4] + z * kCos[5])))));
  const auto odd = (k == 1.0) | (k == 3.0);
  const V s0 = odd ? cr : sr, c0 = odd ? sr : cr;
  s = k >= 2.0 ? -s0 : s0;
  c = (k == 1.0) | (k == 2.0) ? -c0 : c0;
}

// All nodes of a rule on the piece of centre (cm, sm) and half-width hw, W at a time: node j at
// psi = mid + sign[j] hw x[j] (x[j] >= 0), by angle addition as in integrate_arc, of length hw w[j];
// the arrays hold n nodes padded to a multiple of W. Their loads are added to sums (fx, fz, torque)
// node after node in the order of the arrays, as add_node adds them.
template <class V, int W>
inline void rule_loads(const NodeContext& k, double cm, double sm, double hw, const double* x, const double* sign,
                       const double* w, int n, double* sums) {
  double sx = sums[0], sz = sums[1], st = sums[2];
  for (int i = 0; i < n; i += W) {
    V xv, sv, wv;
    for (int j = 0; j < W; ++j) {
      xv[j] = x[i + j];
      sv[j] = sign[i + j];
      wv[j] = w[i + j];
    }
    V so, co;
    offset_sincos(hw * xv, so, co);
    const V sos = so * sv;  // exact: sign is +-1
    const V c = cm * co - sm * sos, sn = sm * co + cm * sos;
    V fx, fz, tq;
    if (!node_loads(k, c, sn, hw * wv, fx, fz, tq)) continue;
    const int used = n - i < W ? n - i : W;
    for (int j = 0; j < used; ++j) {  // a dead lane adds +0: the sums, never -0, stay as they are
      sx += fx[j];
      sz += fz[j];
      st += tq[j];
    }
  }
  sums[0] = sx;
  sums[1] = sz;
  sums[2] = st;
}
