#pragma once
// Small worlds for the engine tests.
#include <cmath>
#include <utility>
#include <vector>

#include "core/random.hpp"
#include "cutter_dem/engine/bond_law.hpp"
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

/// The pairs of w that touch now (ids), in the Verlet list's order. The world must have been
/// prepared (its Verlet pairs built).
inline std::vector<std::pair<ParticleId, ParticleId>> touching_pairs(const World& w) {
  const Particles& P = w.particles();
  std::vector<std::pair<ParticleId, ParticleId>> touching;
  for (const PairKey k : w.verlet_pair_keys()) {
    const auto a = static_cast<ParticleId>(k >> 32), b = static_cast<ParticleId>(k & 0xffffffffu);
    const auto i = w.index_of(a), j = w.index_of(b);
    const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], rs = P.radius[i] + P.radius[j];
    if (dx * dx + dy * dy < rs * rs) touching.emplace_back(a, b);
  }
  return touching;
}

/// Bonds every pair of w that touches now (Ē_c `modulus`, κ̄ 2.5, λ̄ 1, σ̄_c = c̄ = `strength`, φ̄ 0);
/// returns how many bonds it made. The world must have been prepared (its Verlet pairs built).
inline std::size_t bond_touching_pairs(World& w, double modulus, double strength) {
  const Particles& P = w.particles();
  const std::vector<std::pair<ParticleId, ParticleId>> touching = touching_pairs(w);
  for (auto [a, b] : touching)
    w.add_bond(a, b, make_bond_properties(P.radius[w.index_of(a)], P.radius[w.index_of(b)], modulus, 2.5, 1.0, strength,
                                          strength, 0.0));
  return touching.size();
}

}  // namespace drillsim::dem::test_worlds
