// Private: the arc quadrature's node loads for several nodes at once, in the lanes of a GCC/Clang
// vector type (force_model.cpp). Written once, generic in the vector type V of W doubles; force_model.cpp
// includes it twice, in namespace lanes2 (2 lanes, the x86-64 baseline SSE2) and, compiled for AVX,
// in namespace lanes4 (4 lanes; used where the processor has AVX). No include guard on purpose.
//
// Every lane does the operations of the scalar node (add_node, element_load, leading_weight,
// speed_ramp, li_angles_of, AlphaModel::eval_unit for the Fourier alpha) in the same order, so each
// lane's load is the scalar load bit for bit (no FMA: neither target contracts). Comparisons follow
// the scalar branches, NaN included.

// NodeContext: the state and the medium of the nodes (force_model.cpp, defined once before both inclusions).

// Loads of the W nodes (c[j], sn[j], len[j]); live[j] = 0 where the scalar node adds nothing (above
// the surface, or weight 0).
template <class V, int W>
inline void node_loads(const NodeContext& k, const double* cp, const double* snp, const double* lenp, double* fx_out,
                       double* fz_out, double* tq_out, int* live_out) {
  using M = decltype(V{} < V{});  // lane masks: all ones or zero
  V c, sn, len;
  for (int j = 0; j < W; ++j) {
    c[j] = cp[j];
    sn[j] = snp[j];
    len[j] = lenp[j];
  }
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
  for (int j = 0; j < W; ++j) {
    live_out[j] = live[j] != 0;
    any = any || live[j] != 0;
  }
  if (!any) return;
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
  for (int j = 0; j < W; ++j) {
    fx_out[j] = fx[j];
    fz_out[j] = fz[j];
    tq_out[j] = tq[j];
  }
}
