// A sliding contact's shear state survives neighbour-list rebuilds: the same run with a rebuild
// forced before every step (re-sorting, new pair slots) gives the same bits as without.
#include <gtest/gtest.h>

#include "cutter_dem/engine/world.hpp"

using namespace drillsim::dem;

namespace {
// A disk pressed onto a row of disks and dragged along it: its contacts carry shear.
World sliding_row() {
  WorldSettings s;
  s.fixed_timestep = 2e-8;
  World w(s);
  ContactModel m;
  m.kn = 1e8;
  m.friction = 0.5;
  w.set_contact_model(m);
  for (int k = 0; k < 6; ++k) w.add_particle(2e-3 * k, 0.0, 1e-3, 2600.0);
  w.add_particle(3e-3, 1.72e-3, 1e-3, 2600.0);  // sits in the gap, overlapping two disks
  return w;
}

void drive(World& w, bool rebuild_every_step, double* shear_seen) {
  for (int s = 0; s < 3000; ++s) {
    Particles& P = w.particles();
    for (std::size_t k = 0; k < P.size(); ++k) {
      const bool top = P.id[k] == 6;
      P.vx[k] = top ? 0.05 : 0.0;
      P.vy[k] = top ? -0.001 : 0.0;
      P.omega[k] = 0.0;
    }
    if (rebuild_every_step) w.request_rebuild();
    w.step();
  }
  const Particles& P = w.particles();
  *shear_seen = P.fx[w.index_of(6)];
}
}  // namespace

TEST(ContactState, SlidingShearStateSurvivesNeighbourListRebuilds) {
  World a = sliding_row(), b = sliding_row();
  double fa = 0, fb = 0;
  drive(a, false, &fa);
  drive(b, true, &fb);
  EXPECT_GT(b.rebuild_count(), 2999);
  EXPECT_LT(a.rebuild_count(), b.rebuild_count());
  ASSERT_NE(fa, 0.0) << "the dragged disk must feel shear";
  EXPECT_EQ(fa, fb);
  EXPECT_EQ(a.state_hash(), b.state_hash());
}
