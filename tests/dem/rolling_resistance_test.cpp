// The rolling-resistance law (rolling_resistance.hpp) alone, and in the engine: a disk rolling on
// a floor is stopped by it at the rate its cap sets, and a pair turning as one rigid body feels none.
#include <gtest/gtest.h>

#include <cmath>

#include "cutter_dem/engine/rolling_resistance.hpp"
#include "cutter_dem/engine/world.hpp"

using namespace drillsim::dem;

TEST(RollingResistance, SpringResistsTheRelativeRotationUpToItsCapThenSlipsAndDissipates) {
  const double kn = 1e8, mu_r = 0.2, rr = 1e-3, fn = 1000.0, dt = 1e-6;
  const double kr = rolling_stiffness(kn, mu_r, rr), cap = mu_r * rr * fn;
  EXPECT_DOUBLE_EQ(kr, 2.25 * kn * mu_r * mu_r * rr * rr);  // Ai et al. 2011, eq. 16
  // elastic: M ← M − k_r ω Δt, no slip
  const RollingResponse a = rolling_resistance(1.0, fn, 0.0, mu_r, rr, kr, dt);
  EXPECT_DOUBLE_EQ(a.moment, -kr * 1.0 * dt);
  EXPECT_EQ(a.slip, 0.0);
  const RollingResponse back = rolling_resistance(-1.0, fn, a.moment, mu_r, rr, kr, dt);
  EXPECT_NEAR(back.moment, 0.0, 1e-18);  // a reversed rotation unloads the spring: no reversal chatter
  // plastic: capped at μ_r R_r F_n, the excess dissipated as (|M_trial| − |M|)|M|/k_r
  const double big = 10.0 * cap / (kr * dt);
  const RollingResponse slip = rolling_resistance(big, fn, 0.0, mu_r, rr, kr, dt);
  EXPECT_DOUBLE_EQ(slip.moment, -cap);
  EXPECT_NEAR(slip.slip, (kr * big * dt - cap) * cap / kr, 1e-12 * slip.slip);
  EXPECT_GT(slip.slip, 0.0);
  EXPECT_EQ(rolling_resistance(5.0, 0.0, 0.0, mu_r, rr, kr, dt).moment, 0.0);  // no load, no resistance
  EXPECT_DOUBLE_EQ(rolling_strain_energy(cap, kr), 0.5 * cap * cap / kr);
}

namespace {
World disk_on_floor(double rolling_friction) {
  WorldSettings s;
  s.gravity_y = -9.81;
  World w(s);
  ContactModel m;
  m.kn = 1e6;
  m.friction = 0.5;
  m.rolling_friction = rolling_friction;
  m.normal_damping_ratio = 0.3;
  w.set_contact_model(m);
  w.add_particle(0.0, 1e-3 - 1e-7, 1e-3, 2600.0);
  Wall floor;
  floor.model = m;
  floor.ax = -1.0; floor.bx = 1.0;
  w.add_wall(floor);
  w.particles().vx[0] = 0.5;
  w.particles().omega[0] = -500.0;  // rolling without slip to the right: v = −ω R
  return w;
}
}  // namespace

TEST(RollingResistance, DiskRollingOnAFloorStopsWithItAndRollsOnWithout) {
  World free_disk = disk_on_floor(0.0), resisted = disk_on_floor(0.3);
  free_disk.run(3000);  // 0.14 s: the resisted disk is slowed, not yet stopped
  resisted.run(3000);
  std::printf("after %.3g s: free disk v = %.4g m/s, resisted v = %.4g m/s\n", free_disk.time(),
              free_disk.particles().vx[0], resisted.particles().vx[0]);
  EXPECT_NEAR(free_disk.particles().vx[0], 0.5, 1e-3);  // pure rolling loses nothing
  // decelerated by about μ_r R_r F_n / (I + m R²) · R = μ_r g · (R_r/R) / 1.5 (R_r = R on a wall)
  const double t = resisted.time(), expected = std::max(0.0, 0.5 - 0.3 * 9.81 / 1.5 * t);
  EXPECT_GT(expected, 0.05);
  EXPECT_NEAR(resisted.particles().vx[0], expected, 0.01);  // measured 0.2181 against 0.2175
  EXPECT_LT(resisted.particles().vx[0], 0.5 - 0.1);
}

TEST(RollingResistance, PairTurningAsOneRigidBodyFeelsNoRollingMoment) {
  // Two touching disks spinning at the same rate about their own centres and orbiting nothing:
  // ω_i = ω_j, no relative rotation: the law gives zero whatever μ_r.
  WorldSettings s;
  World w(s);
  ContactModel m;
  m.kn = 1e6;
  m.friction = 0.0;
  m.rolling_friction = 0.5;
  w.set_contact_model(m);
  w.add_particle(0.0, 0.0, 1e-3, 2600.0);
  w.add_particle(2e-3 - 1e-7, 0.0, 1e-3, 2600.0);
  w.particles().omega[0] = w.particles().omega[1] = 40.0;
  w.run(100);
  EXPECT_DOUBLE_EQ(w.particles().omega[w.index_of(0)], 40.0);
  EXPECT_DOUBLE_EQ(w.particles().omega[w.index_of(1)], 40.0);
}

TEST(RollingResistance, MomentIsContactStateThatSurvivesRebuilds) {
  // A rolling disk decelerating on a floor, against a disk it leans on: with a neighbour-list
  // rebuild forced every 7 steps the trajectory is the same bits as without (the moments are
  // carried by pair key); were the moment dropped at a rebuild the disk would roll on faster.
  auto run = [](bool rebuild) {
    World w = disk_on_floor(0.3);
    w.settings().fixed_timestep = 2e-5;  // a rebuild must not change the step (it recomputes the automatic one)
    w.add_particle(2e-3 - 1e-6, 1e-3 - 1e-7, 1e-3, 2600.0);
    for (int k = 0; k < 2000; ++k) {
      if (rebuild && k % 7 == 0) w.request_rebuild();
      w.step();
    }
    return w.state_hash();
  };
  EXPECT_EQ(run(true), run(false));
}
