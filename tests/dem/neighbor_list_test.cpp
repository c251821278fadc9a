// Oracle tests (HOOMD neighborlist_comparison_test spirit): the cell-list
// Verlet list equals the O(N^2) brute force on random packings.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "dem_test_util.hpp"
#include "drft/dem/neighbor_list.hpp"

namespace drft::dem {
namespace {

Particles random_packing(int n, double box, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, box), rad(0.8e-3, 1.2e-3);
  std::vector<double> x, z, r;
  for (int k = 0; k < n; ++k) {
    x.push_back(pos(rng));
    z.push_back(-pos(rng));
    r.push_back(rad(rng));
  }
  return make_particles(x, z, r, MassModel::Disc, 2500.0, 0.5);
}

std::set<std::pair<int, int>> list_pairs(const NeighborList& nl) {
  std::set<std::pair<int, int>> s;
  for (std::size_t i = 0; i + 1 < nl.row_start().size(); ++i) {
    for (int k = nl.row_start()[i]; k < nl.row_start()[i + 1]; ++k) {
      s.emplace(static_cast<int>(i), nl.neighbors()[static_cast<std::size_t>(k)]);
    }
  }
  return s;
}

TEST(NeighborList, EqualsBruteForceOnRandomPackings) {
  for (unsigned seed : {1u, 2u, 3u}) {
    for (double box : {0.02, 0.05}) {  // dense (heavy overlaps) and loose
      const Particles p = random_packing(400, box, seed);
      const double skin = 0.3e-3;
      NeighborList nl(skin);
      nl.build(p);
      const auto brute = brute_force_pairs(p, skin);
      const std::set<std::pair<int, int>> expected(brute.begin(), brute.end());
      EXPECT_EQ(list_pairs(nl), expected) << "seed " << seed << " box " << box;
    }
  }
}

TEST(NeighborList, NeverMissesAContactBetweenRebuilds) {
  Particles p = random_packing(300, 0.03, 7);
  const double skin = 0.3e-3;
  NeighborList nl(skin);
  nl.build(p);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> step(0.0, 0.02e-3);
  int rebuilds = 0;
  for (int it = 0; it < 300; ++it) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.x_m[i] += step(rng);
      p.z_m[i] += step(rng);
    }
    if (nl.needs_rebuild(p)) {
      nl.build(p);
      ++rebuilds;
      const auto brute = brute_force_pairs(p, skin);
      const std::set<std::pair<int, int>> expected(brute.begin(), brute.end());
      ASSERT_EQ(list_pairs(nl), expected);
    }
    const auto listed = list_pairs(nl);
    for (const auto& c : brute_force_pairs(p, 0.0)) {
      ASSERT_TRUE(listed.count(c)) << "contact " << c.first << "-" << c.second << " missing at step " << it;
    }
  }
  EXPECT_GT(rebuilds, 3);
  EXPECT_LT(rebuilds, 300);
}

// Pairs (i < j) with centre distance < r_i + r_j + a_i + a_j (per-grain allowances).
std::set<std::pair<int, int>> allowance_pairs(const Particles& p, const std::vector<double>& a) {
  std::set<std::pair<int, int>> s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x_m[i] - p.x_m[j], dz = p.z_m[i] - p.z_m[j];
      const double cut = p.radius_m[i] + p.radius_m[j] + (a[i] + a[j]);
      if (dx * dx + dz * dz < cut * cut) s.emplace(static_cast<int>(i), static_cast<int>(j));
    }
  }
  return s;
}

// A loose packing in which every 10th grain flies at up to 6 m/s (ejecta).
Particles with_ejecta(unsigned seed) {
  Particles p = random_packing(400, 0.04, seed);
  std::mt19937_64 rng(seed + 100);
  std::uniform_real_distribution<double> slow(-0.05, 0.05), fast(-6.0, 6.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool ejecta = i % 10 == 0;
    p.vx_mps[i] = ejecta ? fast(rng) : slow(rng);
    p.vz_mps[i] = ejecta ? fast(rng) : slow(rng);
  }
  return p;
}

TEST(NeighborList, AdaptiveAllowancesMatchBruteForce) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Particles p = with_ejecta(seed);
    const double skin = 0.3e-3;
    NeighborList nl(skin, 25 * 1e-5);
    nl.build(p);
    ASSERT_GT(nl.max_allowance(), 0.5 * skin);
    for (double a : nl.allowance()) ASSERT_GE(a, 0.5 * skin);
    EXPECT_EQ(list_pairs(nl), allowance_pairs(p, nl.allowance())) << "seed " << seed;
  }
}

TEST(NeighborList, AdaptiveAllowancesNeverMissAContactAndRebuildLess) {
  const double skin = 0.3e-3, dt = 1e-5;
  int rebuilds[2] = {0, 0};
  for (int adaptive = 0; adaptive < 2; ++adaptive) {
    Particles p = with_ejecta(9);
    NeighborList nl(skin, adaptive ? 25 * dt : 0.0);
    nl.build(p);
    for (int it = 0; it < 400; ++it) {
      for (std::size_t i = 0; i < p.size(); ++i) {
        p.x_m[i] += dt * p.vx_mps[i];
        p.z_m[i] += dt * p.vz_mps[i];
      }
      if (nl.needs_rebuild(p)) {
        nl.build(p);
        ++rebuilds[adaptive];
        ASSERT_EQ(list_pairs(nl), allowance_pairs(p, nl.allowance()));
      }
      const auto listed = list_pairs(nl);
      for (const auto& c : brute_force_pairs(p, 0.0)) {
        ASSERT_TRUE(listed.count(c)) << "contact " << c.first << "-" << c.second << " missing at step " << it;
      }
    }
  }
  EXPECT_LT(rebuilds[1] * 4, rebuilds[0]) << "uniform " << rebuilds[0] << ", adaptive " << rebuilds[1];
}

TEST(NeighborList, RebuildCarriesHistoryByIdPair) {
  Particles p = random_packing(200, 0.02, 5);
  NeighborList nl(0.3e-3);
  nl.build(p);
  std::vector<PairHistory> h;
  for (const auto& c : brute_force_pairs(p, 0.0)) h.push_back({c.first, c.second, 1e-6 * c.first, -2e-7 * c.second});
  ASSERT_GT(h.size(), 10u);
  nl.import_history(h);
  // Move every grain a little (below skin/2) and rebuild twice.
  for (std::size_t i = 0; i < p.size(); ++i) p.x_m[i] += 1e-6 * static_cast<double>(i % 7);
  nl.build(p);
  nl.build(p);
  const auto out = nl.export_history();
  ASSERT_EQ(out.size(), h.size());
  for (std::size_t k = 0; k < h.size(); ++k) {
    EXPECT_EQ(out[k].i, h[k].i);
    EXPECT_EQ(out[k].j, h[k].j);
    EXPECT_EQ(out[k].xi_t_m, h[k].xi_t_m);
    EXPECT_EQ(out[k].xi_roll_m, h[k].xi_roll_m);
  }
}

}  // namespace
}  // namespace drft::dem
