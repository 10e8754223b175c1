#pragma once
// A canonical key for an interacting pair, independent of where the two partners are stored.
// Storage indices change whenever particles are re-sorted into cell order; ids never change, so
// contact and bond state is carried across neighbour-list rebuilds by this key.
#include <cstdint>

namespace drillsim::dem {

using ParticleId = std::uint32_t;
using PairKey = std::uint64_t;

/// Key of a particle-particle pair: (smaller id) << 32 | (larger id).
inline PairKey pair_key(ParticleId a, ParticleId b) {
  const ParticleId lo = a < b ? a : b, hi = a < b ? b : a;
  return (static_cast<PairKey>(lo) << 32) | hi;
}

/// Key of a wall-particle pair: wall index << 32 | particle id (a separate key space).
inline PairKey wall_key(std::uint32_t wall, ParticleId p) { return (static_cast<PairKey>(wall) << 32) | p; }

}  // namespace drillsim::dem
