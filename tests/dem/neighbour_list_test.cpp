// The Verlet list (cell grid + skin) holds exactly the pairs a brute-force search finds closer
// than R_A + R_B + skin, and between rebuilds every touching pair is in it.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "dem_test_util.hpp"

using namespace drillsim::dem;

namespace {
std::set<PairKey> brute_force(const World& w, double skin) {
  const Particles& P = w.particles();
  std::set<PairKey> out;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::size_t j = i + 1; j < P.size(); ++j) {
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], c = P.radius[i] + P.radius[j] + skin;
      if (dx * dx + dy * dy < c * c) out.insert(pair_key(P.id[i], P.id[j]));
    }
  return out;
}
}  // namespace

TEST(NeighbourList, EqualsBruteForceSearch) {
  World w = test_worlds::random_cluster(700, 5);
  w.prepare();
  const std::set<PairKey> expected = brute_force(w, w.skin());
  const std::set<PairKey> got(w.verlet_pair_keys().begin(), w.verlet_pair_keys().end());
  EXPECT_EQ(got.size(), w.verlet_pair_keys().size()) << "a pair listed twice";
  EXPECT_EQ(got, expected);
  EXPECT_GT(expected.size(), 700u);
}

TEST(NeighbourList, HoldsEveryTouchingPairBetweenRebuilds) {
  World w = test_worlds::random_cluster(500, 9);
  for (int s = 0; s < 600; ++s) {
    w.step();
    if (s % 50 != 0) continue;
    const std::set<PairKey> listed(w.verlet_pair_keys().begin(), w.verlet_pair_keys().end());
    for (const PairKey k : brute_force(w, 0.0)) ASSERT_TRUE(listed.count(k)) << "step " << s;
  }
  EXPECT_GT(w.rebuild_count(), 1);
}
