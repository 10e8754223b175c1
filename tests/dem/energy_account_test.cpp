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
  test_worlds::bond_touching_pairs(w, 5e9, 3e6);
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
