#pragma once
// Small worlds for the engine tests.
#include <cmath>

#include "core/random.hpp"
#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem::test_worlds {

/// A random, slightly overlapping cluster of n disks in a square box (walls optional).
inline World random_cluster(int n, std::uint64_t seed, double r = 1e-3, bool walls = true) {
  WorldSettings s;
  World w(s);
  ContactModel m;
  m.modulus = 5e9;
  m.friction = 0.5;
  m.normal_damping_ratio = 0.05;
  w.set_contact_model(m);
  Random rng(seed);
  // On a jittered square lattice, spacing 2 r, radii in [0.99 r, 1.03 r]: a dense cluster whose
  // neighbours overlap by at most a few % of r.
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double spacing = 2.0 * r, side = per_row * spacing + 0.1 * r;
  for (int k = 0; k < n; ++k) {
    const double cx = (k % per_row + 0.5) * spacing + rng.uniform(-0.03, 0.03) * r;
    const double cy = (k / per_row + 0.5) * spacing + rng.uniform(-0.03, 0.03) * r;
    const auto id = w.add_particle(cx, cy, rng.uniform(0.99 * r, 1.03 * r), 2650.0);
    auto& p = w.particles();
    p.vx[w.index_of(id)] = rng.uniform(-0.05, 0.05);
    p.vy[w.index_of(id)] = rng.uniform(-0.05, 0.05);
    p.omega[w.index_of(id)] = rng.uniform(-10.0, 10.0);
  }
  if (walls) {
    Wall wall;
    wall.model = m;
    auto add = [&](double ax, double ay, double bx, double by) {
      wall.ax = ax; wall.ay = ay; wall.bx = bx; wall.by = by;
      w.add_wall(wall);
    };
    add(0, 0, side, 0); add(side, 0, side, side); add(side, side, 0, side); add(0, side, 0, 0);
  }
  return w;
}

}  // namespace drillsim::dem::test_worlds
