// An undamped, frictionless (or frictional but non-slipping) collision of two disks conserves
// energy: the kinetic energy after they separate equals the one before, to the O(Δt²) error of
// the central-difference scheme.
#include <gtest/gtest.h>

#include <cmath>

#include "cutter_dem/engine/world.hpp"

using namespace drillsim::dem;

namespace {
double kinetic(const World& w) { return w.energy().kinetic; }

World two_disks(double friction, double vy_offset) {
  WorldSettings s;
  s.timestep_safety = 0.1;
  s.track_energy = true;
  World w(s);
  ContactModel m;
  m.kn = 1e8;
  m.friction = friction;
  w.set_contact_model(m);
  w.add_particle(0.0, 0.0, 1e-3, 2600.0);
  w.add_particle(2.5e-3, vy_offset, 1.2e-3, 2600.0);
  w.particles().vx[0] = 1.0;
  w.particles().vx[1] = -0.5;
  return w;
}
}  // namespace

TEST(ElasticCollision, HeadOnUndampedCollisionConservesKineticEnergy) {
  World w = two_disks(0.0, 0.0);
  const double e0 = kinetic(w);
  double min_ke = e0;
  for (int s = 0; s < 20000; ++s) {
    w.step();
    min_ke = std::min(min_ke, kinetic(w));
    if (w.step_count() > 100 && w.contact_count() == 0 && min_ke < 0.9 * e0) break;
  }
  ASSERT_LT(min_ke, 0.5 * e0) << "the disks never collided";
  ASSERT_EQ(w.contact_count(), 0u);
  EXPECT_NEAR(kinetic(w) / e0, 1.0, 1e-3);
  // momentum is conserved exactly up to round-off
  const Particles& P = w.particles();
  const double px = P.mass[w.index_of(0)] * P.vx[w.index_of(0)] + P.mass[w.index_of(1)] * P.vx[w.index_of(1)];
  const double px0 = P.mass[w.index_of(0)] * 1.0 - P.mass[w.index_of(1)] * 0.5;
  EXPECT_NEAR(px, px0, 1e-12 * std::fabs(px0));
}

TEST(ElasticCollision, ObliqueCollisionWithStickingFrictionConservesEnergyIncludingSpinAndSpring) {
  World w = two_disks(10.0, 0.8e-3);  // μ so large that the contact never slips: no dissipation
  const double e0 = kinetic(w);
  bool touched = false;
  for (int s = 0; s < 40000; ++s) {
    w.step();
    touched = touched || w.contact_count() > 0;
    if (touched && w.contact_count() == 0) break;
  }
  ASSERT_TRUE(touched);
  w.step();  // the force stage of this step sees the contact gone and releases its spring
  // The shear spring still holds energy when the disks part; it is released (and booked as
  // friction) when the contact ends. Kinetic + released = initial.
  const EnergyAccount e = w.energy();
  EXPECT_GT(e.friction, 0.0);
  EXPECT_NEAR((e.kinetic + e.friction) / e0, 1.0, 2e-3);  // O(Δt) of the explicit scheme
  EXPECT_GT(std::fabs(w.particles().omega[0]), 0.0) << "tangential contact must spin the disks";
}
