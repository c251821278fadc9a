// The pair loop with the contact law in SIMD lanes (add_pair_forces, lanes 2 and 4) against the same
// loop one contact at a time (lanes 1): forces, torques, springs, references and woken grains equal
// bit for bit on random crowded grains with random springs, the Coulomb cap often reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "drft/dem/pair_forces.hpp"

namespace drft::dem {
namespace {

// Grains on a jittered lattice closer than their diameters, random velocities and spins.
Particles crowded_grains(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles p;
  const double d = 2e-3;
  for (int row = 0; row < 24; ++row) {
    for (int col = 0; col < 30; ++col) {
      const double r = 0.5 * d * (1.0 + 0.15 * u(rng));
      const std::size_t i = p.add((col + 0.5 * (row % 2)) * 0.97 * d + 0.05 * d * u(rng),
                                  row * 0.86 * d + 0.05 * d * u(rng), r, 2500.0 * r * r, 0.5);
      p.vx_mps[i] = 0.3 * u(rng);
      p.vz_mps[i] = 0.3 * u(rng);
      p.omega_radps[i] = 300.0 * u(rng);
    }
  }
  return p;
}

ContactLaw law(double friction, bool limit_damping) {
  ContactParams c;
  c.youngs_modulus_pa = 1e7;
  c.friction = friction;
  c.limit_damping = limit_damping;
  return make_contact_law(c);
}

struct LoopRun {
  Particles p;
  NeighborList list;
  std::vector<double> fref_x, fref_z;
  std::vector<int> wake;
  PairForceStats stats;
};

// Random springs (some -0.0, some on pairs apart), then one evaluation with the given lanes.
LoopRun run(const ContactLaw& l, int lanes, const std::vector<unsigned char>* frozen, bool full, unsigned seed) {
  LoopRun r{crowded_grains(seed), NeighborList(4e-4), {}, {}, {}, {}};
  r.list.build(r.p);
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& x : r.list.xi_t()) x = u(rng) > 0.8 ? -0.0 : 2e-6 * u(rng);
  for (double& x : r.list.xi_roll()) x = u(rng) > 0.5 ? 0.0 : 1e-6;
  r.fref_x.resize(r.list.pair_count());
  r.fref_z.resize(r.list.pair_count());
  for (std::size_t k = 0; k < r.fref_x.size(); ++k) {
    r.fref_x[k] = 0.5 * u(rng);
    r.fref_z[k] = 0.5 * u(rng);
  }
  std::fill(r.p.fx_n.begin(), r.p.fx_n.end(), 0.0);
  std::fill(r.p.fz_n.begin(), r.p.fz_n.end(), 0.0);
  std::fill(r.p.torque_nm.begin(), r.p.torque_nm.end(), 0.0);
  if (frozen == nullptr) {
    r.stats = add_pair_forces(l, r.list, 1e-5, r.p, lanes);
    return r;
  }
  FreezeView v;
  v.frozen = frozen->data();
  v.fref_x = r.fref_x.data();
  v.fref_z = r.fref_z.data();
  v.full = full;
  v.tolerance = 0.1;
  v.weight_mps2 = 9.81;
  v.wake = &r.wake;
  r.stats = add_pair_forces(l, r.list, 1e-5, r.p, v, lanes);
  return r;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expect_same(const LoopRun& a, const LoopRun& b) {
  EXPECT_EQ(a.stats.contacts, b.stats.contacts);
  EXPECT_EQ(a.stats.max_overlap_m, b.stats.max_overlap_m);
  EXPECT_TRUE(same_bits(a.p.fx_n, b.p.fx_n));
  EXPECT_TRUE(same_bits(a.p.fz_n, b.p.fz_n));
  EXPECT_TRUE(same_bits(a.p.torque_nm, b.p.torque_nm));
  NeighborList la = a.list, lb = b.list;
  EXPECT_TRUE(same_bits(la.xi_t(), lb.xi_t()));
  EXPECT_TRUE(same_bits(la.xi_roll(), lb.xi_roll()));
  EXPECT_TRUE(same_bits(a.fref_x, b.fref_x));
  EXPECT_TRUE(same_bits(a.fref_z, b.fref_z));
  EXPECT_EQ(a.wake, b.wake);
}

TEST(PairLanes, PlainLoopIsBitIdenticalForTwoAndFourLanes) {
  for (const auto& [mu, limit] : {std::pair{0.5, false}, std::pair{0.05, true}, std::pair{0.0, false}}) {
    const ContactLaw l = law(mu, limit);
    const LoopRun one = run(l, 1, nullptr, false, 7);
    ASSERT_GT(one.stats.contacts, 500u);
    for (const int lanes : {2, 4}) expect_same(one, run(l, lanes, nullptr, false, 7));
  }
}

TEST(PairLanes, FreezingLoopIsBitIdenticalForTwoAndFourLanes) {
  std::mt19937 rng(11);
  std::vector<unsigned char> frozen(24 * 30);
  for (auto& f : frozen) f = rng() % 3 == 0 ? 0 : 1;
  const ContactLaw l = law(0.3, false);
  for (const bool full : {false, true}) {
    const LoopRun one = run(l, 1, &frozen, full, 5);
    if (!full) EXPECT_FALSE(one.wake.empty());
    for (const int lanes : {2, 4}) expect_same(one, run(l, lanes, &frozen, full, 5));
  }
}

}  // namespace
}  // namespace drft::dem
