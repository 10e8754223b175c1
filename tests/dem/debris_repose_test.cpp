// The model's debris (loose grains of the material, no bonds) stands at an angle of repose, and
// rolling resistance (rolling_resistance.hpp) steepens it: free disks roll and spread, angular
// fragments do not (issue #12 item 2). A square column of 400 grains slumps behind a dam drawn back
// at 0.1 m/s (cutter_dem/debris/repose_pile.hpp). Measured (seed 1, μ 0.5, rolling spring of
// rolling_resistance.hpp): μ_r 0 → 12.4°, 0.3 → 17.0°. (With the first, stateless form of the
// law: 0.1 → 16.7°, 0.3 → 17.8°, seed 2 19.5°, 0.6 → 15.6°; μ 0.8 and μ_r 0.3, 19.1°.) Above μ_r ≈
// 0.1 the 2D disk pile is limited by the packing, not by rolling (docs/cutting.md, "Debris").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cutter_dem/debris/repose_pile.hpp"

using namespace drillsim::dem;

namespace {
double repose_deg(double rolling_friction) {
  Material m;
  m.radius_min = 1e-3;
  m.rolling_friction = rolling_friction;
  const ReposeResult r = repose_pile(m);
  std::printf("mu_r %.2f: angle of repose %.1f deg, pile %.1f x %.1f mm, kinetic energy %.3g J/m\n", rolling_friction,
              r.angle_rad * 180 / M_PI, r.width_m * 1e3, r.height_m * 1e3, r.kinetic_energy_J_per_m);
  EXPECT_LT(r.kinetic_energy_J_per_m, 0.01) << "the pile is not at rest";
  return r.angle_rad * 180 / M_PI;
}
}  // namespace

TEST(DebrisRepose, PileOfRollingResistantGrainsStandsSteeperThanFreeDisks) {
  const double free_disks = repose_deg(0.0), resistant = repose_deg(0.3);
  EXPECT_NEAR(free_disks, 12.5, 3.0);
  EXPECT_NEAR(resistant, 18.5, 3.0);
  EXPECT_GT(resistant, free_disks + 3.0);
}
