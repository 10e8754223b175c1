// Same inputs -> same bits with 1 and 2 threads (hash of the final state), for a bonded,
// damped assembly pressed by a moving wall, with bonds breaking on the way.
#include <gtest/gtest.h>
#include <omp.h>

#include "cutter_dem/engine/bond_law.hpp"
#include "dem_test_util.hpp"

using namespace drillsim::dem;

namespace {
std::uint64_t run(int threads, std::size_t* cracks) {
  omp_set_num_threads(threads);
  World w = test_worlds::random_cluster(2500, 21);
  w.settings().local_damping = 0.3;
  w.settings().min_parallel_particles = 0;  // exercise the threaded path on a small world
  w.settings().track_energy = true;
  w.run(100);
  // bond every touching pair, then crush with the top wall
  test_worlds::bond_touching_pairs(w, 5e9, 2e6);
  w.walls()[2].motion = WallMotion::Velocity;
  w.walls()[2].vy = -2.0;
  w.run(500);
  *cracks = w.broken_bonds().size();
  const std::uint64_t h = w.state_hash();
  omp_set_num_threads(1);
  return h;
}
}  // namespace

TEST(ThreadDeterminism, SameSeedGivesSameBitsWithOneAndTwoThreads) {
  std::size_t c1 = 0, c2 = 0;
  const std::uint64_t h1 = run(1, &c1), h2 = run(2, &c2);
  EXPECT_GT(c1, 0u) << "the test should break bonds";
  EXPECT_EQ(c1, c2);
  EXPECT_EQ(h1, h2);
}
