// The energy account closes: stored − stored at start = work in − dissipated, for a bonded,
// frictional, locally damped assembly crushed by a moving wall under gravity (bonds breaking).
#include <gtest/gtest.h>

#include <cmath>

#include "cutter_dem/engine/bond_law.hpp"
#include "dem_test_util.hpp"

using namespace drillsim::dem;

TEST(EnergyAccount, BalanceClosesForDampedFrictionalBondedCompression) {
  World w = test_worlds::random_cluster(400, 13);
  w.settings().local_damping = 0.3;
  w.settings().track_energy = true;
  w.settings().gravity_y = -9.81;
  w.prepare();
  const Particles& P = w.particles();
  std::vector<std::pair<ParticleId, ParticleId>> touching;
  for (const PairKey k : w.verlet_pair_keys()) {
    const auto a = static_cast<ParticleId>(k >> 32), b = static_cast<ParticleId>(k & 0xffffffffu);
    const auto i = w.index_of(a), j = w.index_of(b);
    const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], rs = P.radius[i] + P.radius[j];
    if (dx * dx + dy * dy < rs * rs) touching.emplace_back(a, b);
  }
  for (auto [a, b] : touching)
    w.add_bond(a, b, make_bond_properties(P.radius[w.index_of(a)], P.radius[w.index_of(b)], 5e9, 2.5, 1.0, 3e6, 3e6,
                                          0.0));
  w.walls()[2].motion = WallMotion::Velocity;
  w.walls()[2].vy = -1.0;
  w.run(3000);
  const EnergyAccount e = w.energy();
  ASSERT_GT(w.broken_bonds().size(), 10u);
  ASSERT_GT(e.wall_work, 0.0);
  EXPECT_GT(e.friction, 0.0);
  EXPECT_GT(e.local_damping, 0.0);
  EXPECT_GT(e.broken_bonds, 0.0);
  const double scale = e.input() + e.initial_stored;
  RecordProperty("relative_imbalance", std::to_string(e.imbalance() / scale));
  EXPECT_LT(std::fabs(e.imbalance()) / scale, 0.03)
      << "stored " << e.stored() << " initial " << e.initial_stored << " in " << e.input() << " out "
      << e.dissipated();
}
