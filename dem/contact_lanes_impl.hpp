// Private: the contact law (evaluate_contact for hertz_material / tsuji family / mindlin / no rolling)
// and the pair geometry of the pair loop for several contacts at once, in the lanes of a GCC vector
// type V. contact_lanes.cpp includes it twice, in namespace lanes2 (SSE2) and, compiled for AVX, in
// lanes4. Every lane does the scalar operations in the same order (no FMA: neither target contracts);
// the Coulomb cap's branches are masks. No include guard on purpose.

template <class V>
inline V lane_load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class V>
inline void lane_store(double* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

// |x| and copysign(mag, s) by the sign bit, as std::fabs and std::copysign.
template <class V>
inline V lane_abs(V x) {
  using M = decltype(V{} < V{});
  const M sign = (M)(-V{});  // -0.0: the sign bit only
  return (V)((M)x & ~sign);
}

template <class V>
inline V lane_copysign(V mag, V s) {
  using M = decltype(V{} < V{});
  const M sign = (M)(-V{});
  return (V)(((M)mag & ~sign) | ((M)s & sign));
}

// Contacts c .. c + W - 1 of b.
template <class V>
inline void contact_group(const LaneLaw& law, double dt, ContactBatch& b, int c) {
  using M = decltype(V{} < V{});
  const V zero = V{};
  const V dx = lane_load<V>(&b.dx[c]), dz = lane_load<V>(&b.dz[c]);
  const V r = lane_sqrt(lane_load<V>(&b.r2[c]));
  const V inv_r = 1.0 / r;
  const V nx = dx * inv_r, nz = dz * inv_r;
  const V delta = lane_load<V>(&b.rsum[c]) - r;
  const V r_eff = lane_load<V>(&b.r_eff[c]);
  const V dvx = lane_load<V>(&b.dvx[c]), dvz = lane_load<V>(&b.dvz[c]);
  const V tx = -nz, tz = nx;
  const V vn = dvx * nx + dvz * nz;
  const V vt = dvx * tx + dvz * tz - lane_load<V>(&b.wsum[c]);
  // evaluate_contact
  const V a = lane_sqrt(r_eff * delta);
  const V stiff = law.normal_coef * a;
  const V fne = stiff * delta;
  const V eta_n = law.damp_coef * lane_sqrt(lane_load<V>(&b.m_eff[c]) * stiff);
  const V fdamp = -eta_n * vn;
  V fn = fne + fdamp;
  if (law.limit_damping) fn = fn < zero ? zero : fn;
  const V fncrit = lane_abs(fn);
  const V k = law.tangential_coef * a;
  const V eta_t = law.tangential_damping_ratio * eta_n;
  V xi = lane_load<V>(&b.xi_t[c]) + vt * dt;
  const V fdt = -eta_t * vt;
  V ft = -k * xi + fdt;
  const V cap = law.friction * fncrit;
  const M over = lane_abs(ft) > cap;
  const M reset = over & ~(xi == zero) & (k > zero);
  const V ft_cap = lane_copysign(cap, ft);
  const V xi_cap = -(ft_cap - fdt) / k;
  ft = reset ? ft_cap : (over ? zero : ft);
  xi = reset ? xi_cap : xi;
  const V froll = zero;
  // detail::contact and the pair loop's torques
  lane_store(&b.xi_t[c], xi);
  lane_store(&b.fx[c], fn * nx + ft * tx);
  lane_store(&b.fz[c], fn * nz + ft * tz);
  lane_store(&b.tq_i[c], -(lane_load<V>(&b.ri[c]) - 0.5 * delta) * ft + r_eff * froll);
  lane_store(&b.tq_j[c], -(lane_load<V>(&b.rj[c]) - 0.5 * delta) * ft - r_eff * froll);
  lane_store(&b.delta[c], delta);
}

template <class V>
inline void contact_groups(const LaneLaw& law, double dt, ContactBatch& b, int m) {
  constexpr int W = static_cast<int>(sizeof(V) / sizeof(double));
  for (int c = 0; c < m; c += W) contact_group<V>(law, dt, b, c);
}
