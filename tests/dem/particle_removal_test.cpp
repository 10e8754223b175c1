// Particles leaving the domain are removed, counted and listed; explicit removal works too, and
// the remaining particles keep their ids.
#include <gtest/gtest.h>

#include <algorithm>

#include "cutter_dem/engine/world.hpp"

using namespace drillsim::dem;

TEST(ParticleRemoval, EscapedParticlesAreRemovedCountedAndListed) {
  WorldSettings s;
  s.domain_min_x = -0.01; s.domain_max_x = 0.01;
  s.domain_min_y = -0.01; s.domain_max_y = 0.01;
  s.fixed_timestep = 1e-6;
  World w(s);
  ContactModel m;
  m.kn = 1e7;
  w.set_contact_model(m);
  const auto fast = w.add_particle(0.0, 0.0, 1e-3, 2600.0);
  const auto slow = w.add_particle(0.0, 0.005, 1e-3, 2600.0);  // out of the fast one's way
  const auto gone = w.add_particle(-0.005, 0.0, 1e-3, 2600.0);
  w.particles().vx[w.index_of(fast)] = 20.0;  // leaves the 1 cm box within 500 steps
  w.remove_particle(gone);
  w.run(2000);
  EXPECT_EQ(w.removed_count(), 2u);
  EXPECT_EQ(w.particles().size(), 1u);
  EXPECT_LT(w.index_of(fast), 0);
  EXPECT_LT(w.index_of(gone), 0);
  EXPECT_GE(w.index_of(slow), 0);
  const auto& ids = w.removed_ids();
  EXPECT_NE(std::find(ids.begin(), ids.end(), fast), ids.end());
  EXPECT_NE(std::find(ids.begin(), ids.end(), gone), ids.end());
  EXPECT_GT(w.energy().removed, 0.0);  // the escaped particle's kinetic energy left with it
}
