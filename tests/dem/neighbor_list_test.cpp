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
