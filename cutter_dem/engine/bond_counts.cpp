#include "cutter_dem/engine/bond_counts.hpp"

#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem {

std::vector<int> intact_bonds_per_particle(const World& world) {
  std::vector<int> intact(world.particles().size(), 0);
  // In place (no copy of the bonds' views: a cut calls this at each debris and cleaning pass, and at
  // each step of a pressurised one).
  world.for_each_intact_bond([&](ParticleId a, ParticleId b, const BondForces&, const BondProperties&) {
    ++intact[static_cast<std::size_t>(world.index_of(a))];
    ++intact[static_cast<std::size_t>(world.index_of(b))];
  });
  return intact;
}

}  // namespace drillsim::dem
