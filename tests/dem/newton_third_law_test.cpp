// Newton's third law: on every pair the two partners feel equal and opposite forces, and the
// torques balance the moment of the pair force (angular momentum is conserved).
#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_util.hpp"

using namespace drillsim::dem;

TEST(NewtonThirdLaw, EveryPairOfAClusterPushesEquallyAndOppositely) {
  World cluster = test_worlds::random_cluster(300, 7, 1e-3, false);
  cluster.prepare();
  const Particles& P = cluster.particles();
  int checked = 0;
  for (const PairKey key : cluster.verlet_pair_keys()) {
    const auto a = static_cast<ParticleId>(key >> 32), b = static_cast<ParticleId>(key & 0xffffffffu);
    const auto ia = cluster.index_of(a), ib = cluster.index_of(b);
    // The pair alone, with the same state: the force each partner feels.
    World pair;
    pair.set_contact_model(cluster.contact_model());
    pair.settings().fixed_timestep = 1e-8;
    for (auto k : {ia, ib}) {
      const auto id = pair.add_particle(P.x[k], P.y[k], P.radius[k], P.mass[k] / (M_PI * P.radius[k] * P.radius[k]));
      pair.particles().vx[id] = P.vx[k]; pair.particles().vy[id] = P.vy[k]; pair.particles().omega[id] = P.omega[k];
    }
    pair.step();
    const Particles& Q = pair.particles();
    const auto i = pair.index_of(0), j = pair.index_of(1);
    EXPECT_EQ(Q.fx[i], -Q.fx[j]);
    EXPECT_EQ(Q.fy[i], -Q.fy[j]);
    // torque balance: τ_i + τ_j + (x_j − x_i) × F_j = 0 for forces at the contact point (arms R_i, R_j)
    const double dx = P.x[ib] - P.x[ia], dy = P.y[ib] - P.y[ia];
    const double moment = dx * Q.fy[j] - dy * Q.fx[j];
    const double scale = std::hypot(Q.fx[i], Q.fy[i]) * std::hypot(dx, dy) + 1e-30;
    const double rs = P.radius[ia] + P.radius[ib];
    const double d = std::hypot(dx, dy);
    // With arms R_i and R_j the contact point is exact only at zero overlap: allow the overlap's share.
    EXPECT_NEAR((Q.torque[i] + Q.torque[j] + moment) / scale, 0.0, 2.0 * std::max(0.0, rs - d) / d + 1e-12);
    if (Q.fx[i] != 0.0) ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(NewtonThirdLaw, TotalForceOnAnIsolatedClusterVanishes) {
  World w = test_worlds::random_cluster(400, 11, 1e-3, false);
  w.step();
  const Particles& P = w.particles();
  double fx = 0, fy = 0, scale = 0;
  for (std::size_t k = 0; k < P.size(); ++k) {
    fx += P.fx[k]; fy += P.fy[k];
    scale += std::fabs(P.fx[k]) + std::fabs(P.fy[k]);
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(std::fabs(fx) / scale, 1e-13);
  EXPECT_LT(std::fabs(fy) / scale, 1e-13);
}
