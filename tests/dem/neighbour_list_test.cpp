// The Verlet list (cell grid + skin) holds exactly the pairs a brute-force search finds closer
// than R_A + R_B + skin, and between rebuilds every touching pair is in it.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "cutter_dem/engine/bond_law.hpp"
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
  const std::vector<PairKey> keys = w.verlet_pair_keys();
  const std::set<PairKey> got(keys.begin(), keys.end());
  EXPECT_EQ(got.size(), keys.size()) << "a pair listed twice";
  EXPECT_EQ(got, expected);
  EXPECT_GT(expected.size(), 700u);
}

TEST(NeighbourList, HoldsEveryTouchingPairBetweenRebuilds) {
  World w = test_worlds::random_cluster(500, 9);
  for (int s = 0; s < 600; ++s) {
    w.step();
    if (s % 50 != 0) continue;
    const std::vector<PairKey> keys = w.verlet_pair_keys();
    const std::set<PairKey> listed(keys.begin(), keys.end());
    for (const PairKey k : brute_force(w, 0.0)) ASSERT_TRUE(listed.count(k)) << "step " << s;
  }
  EXPECT_GT(w.rebuild_count(), 1);
}

TEST(NeighbourList, ListsBondedPairsAmongTheNearPairs) {
  // Bonded pairs are not in the Verlet list proper (their contacts are computed with their
  // bonds) but are near pairs all the same: the keys still equal the brute-force search.
  World w = test_worlds::random_cluster(400, 13);
  w.prepare();
  const Particles& P = w.particles();
  std::size_t bonded = 0;
  for (const PairKey k : w.verlet_pair_keys()) {
    const auto a = static_cast<ParticleId>(k >> 32), b = static_cast<ParticleId>(k & 0xffffffffu);
    if ((a + b) % 2 != 0) continue;  // bond about half of them
    const double ra = P.radius[w.index_of(a)], rb = P.radius[w.index_of(b)];
    w.add_bond(a, b, make_bond_properties(ra, rb, 5e9, 2.5, 1.0, 1e7, 1e7, 0.0));
    ++bonded;
  }
  w.prepare();
  ASSERT_GT(bonded, 100u);
  const std::vector<PairKey> keys = w.verlet_pair_keys();
  const std::set<PairKey> got(keys.begin(), keys.end());
  EXPECT_EQ(got.size(), keys.size()) << "a pair listed twice";
  EXPECT_EQ(got, brute_force(w, w.skin()));
}
