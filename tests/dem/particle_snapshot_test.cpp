// A snapshot's bonds and touching pairs are the world's (World::bonds(), World::contacts()), read from the
// world's arrays without copying those views (issue 17 item 4); the per-particle count of intact bonds agrees.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cutter_dem/engine/bond_counts.hpp"
#include "cutter_dem/engine/particle_snapshot.hpp"
#include "dem_test_util.hpp"

namespace drillsim::dem {
namespace {

/// A prepared 144-disk cluster whose touching pairs are joined, every third by faces without a bond
/// (BondState::Interface: in the bond arrays, but not an intact bond), the rest by bonds, then crushed
/// by its top wall for 200 steps so that the bonds carry forces and some break.
World bonded_world_with_slits(std::size_t* joined) {
  World w = test_worlds::random_cluster(144, 11);
  w.settings().local_damping = 0.3;
  w.run(50);
  const Particles& P = w.particles();
  const std::vector<std::pair<ParticleId, ParticleId>> touching = test_worlds::touching_pairs(w);
  for (std::size_t n = 0; n < touching.size(); ++n) {
    const auto [a, b] = touching[n];
    const BondProperties p = make_bond_properties(P.radius[w.index_of(a)], P.radius[w.index_of(b)], 5e9, 2.5, 1.0,
                                                  1e7, 1e7, 0.0);
    if (n % 3 == 0) w.add_interface(a, b, p);
    else w.add_bond(a, b, p);
  }
  *joined = touching.size();
  w.walls()[2].motion = WallMotion::Velocity;
  w.walls()[2].vy = -2.0;
  w.run(200);
  return w;
}

TEST(ParticleSnapshot, BondArraysAreTheWorldsIntactBondsInOrder) {
  std::size_t joined = 0;
  const World w = bonded_world_with_slits(&joined);
  const std::vector<World::BondView> bonds = w.bonds();
  ASSERT_EQ(bonds.size(), w.bond_count());
  ASSERT_GT(bonds.size(), 50u) << "the world should keep intact bonds";
  EXPECT_LT(bonds.size(), joined) << "the slits (and any broken bond) are not intact bonds";
  EXPECT_GT(w.interface_count(), 0u);
  EXPECT_GT(w.broken_bonds().size(), 0u) << "the crush should break some bonds";

  const ParticleSnapshot s = ParticleSnapshot::of(w);
  ASSERT_EQ(s.bond_a.size(), bonds.size());
  ASSERT_EQ(s.bond_b.size(), bonds.size());
  ASSERT_EQ(s.bond_normal.size(), bonds.size());
  ASSERT_EQ(s.bond_shear.size(), bonds.size());
  std::size_t loaded = 0;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    EXPECT_EQ(s.bond_a[k], static_cast<std::uint32_t>(w.index_of(bonds[k].a))) << "bond " << k;
    EXPECT_EQ(s.bond_b[k], static_cast<std::uint32_t>(w.index_of(bonds[k].b))) << "bond " << k;
    // The same doubles, bit for bit (a copy, no arithmetic).
    EXPECT_EQ(s.bond_normal[k], bonds[k].forces.normal) << "bond " << k;
    EXPECT_EQ(s.bond_shear[k], bonds[k].forces.shear) << "bond " << k;
    loaded += bonds[k].forces.normal != 0.0;
  }
  EXPECT_GT(loaded, bonds.size() / 2) << "the crushed bonds should carry forces, or the comparison is of zeros";
  // Each snapshot bond joins the particles the ids name.
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    EXPECT_EQ(s.id[s.bond_a[k]], bonds[k].a);
    EXPECT_EQ(s.id[s.bond_b[k]], bonds[k].b);
  }
}

TEST(ParticleSnapshot, ContactArraysAreTheWorldsTouchingPairsInOrder) {
  std::size_t joined = 0;
  const World w = bonded_world_with_slits(&joined);
  const std::vector<World::ContactView> contacts = w.contacts();
  ASSERT_GT(contacts.size(), 100u);
  std::size_t bonded = 0, pressed = 0;
  for (const auto& c : contacts) { bonded += c.bonded; pressed += c.normal > 0.0; }
  ASSERT_GT(bonded, 0u);
  ASSERT_LT(bonded, contacts.size()) << "the slits' pairs touch without a bond";
  ASSERT_GT(pressed, contacts.size() / 2) << "the crushed pairs should carry forces";

  const ParticleSnapshot s = ParticleSnapshot::of(w);
  ASSERT_EQ(s.contact_a.size(), contacts.size());
  ASSERT_EQ(s.contact_b.size(), contacts.size());
  ASSERT_EQ(s.contact_normal.size(), contacts.size());
  ASSERT_EQ(s.contact_shear.size(), contacts.size());
  ASSERT_EQ(s.contact_bonded.size(), contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    EXPECT_EQ(s.contact_a[k], static_cast<std::uint32_t>(w.index_of(contacts[k].a))) << "pair " << k;
    EXPECT_EQ(s.contact_b[k], static_cast<std::uint32_t>(w.index_of(contacts[k].b))) << "pair " << k;
    EXPECT_EQ(s.contact_normal[k], contacts[k].normal) << "pair " << k;
    EXPECT_EQ(s.contact_shear[k], contacts[k].shear) << "pair " << k;
    EXPECT_EQ(s.contact_bonded[k], contacts[k].bonded ? 1 : 0) << "pair " << k;
  }
}

TEST(IntactBondsPerParticle, CountsEachIntactBondAtBothPartners) {
  std::size_t joined = 0;
  const World w = bonded_world_with_slits(&joined);
  ASSERT_GT(w.bond_count(), 50u);
  std::vector<int> expected(w.particles().size(), 0);
  for (const auto& b : w.bonds()) {
    ++expected[static_cast<std::size_t>(w.index_of(b.a))];
    ++expected[static_cast<std::size_t>(w.index_of(b.b))];
  }
  EXPECT_EQ(intact_bonds_per_particle(w), expected);
  long total = 0;
  for (int c : expected) total += c;
  EXPECT_EQ(total, 2 * static_cast<long>(w.bond_count()));
}

}  // namespace
}  // namespace drillsim::dem
