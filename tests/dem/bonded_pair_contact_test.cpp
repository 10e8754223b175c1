// A bonded pair is one pair: its linear contact (when the disks overlap) and its parallel bond act
// together, F = −(F_n + F̄_n) n + (F_s + F̄_s) t on i (Potyondy & Cundall 2004, §2: the contact
// and the bond act in parallel), and the contact's shear state outlives the bond: when the bond
// breaks the contact goes on, and at the next rebuild its state moves into the Verlet list.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "cutter_dem/engine/bond_law.hpp"
#include "cutter_dem/engine/contact_law.hpp"
#include "cutter_dem/engine/world.hpp"

using namespace drillsim::dem;

namespace {
constexpr double kR = 1e-3, kModulus = 50e9, kKappa = 2.5, kFriction = 0.5, kDt = 1e-9;
constexpr double kOverlap = 1e-6;  // m

struct Pair {
  World world;
  ParticleId a = 0, b = 0;
};

/// Two equal disks overlapping by kOverlap along x, bonded (a = i, b = j: n = +x, t = +y).
Pair bonded_overlapping_pair(double shear_strength) {
  WorldSettings s;
  s.fixed_timestep = kDt;
  Pair p{World(s)};
  ContactModel m;
  m.modulus = kModulus;
  m.stiffness_ratio = kKappa;
  m.friction = kFriction;
  p.world.set_contact_model(m);
  p.a = p.world.add_particle(0.0, 0.0, kR, 2600.0);
  p.b = p.world.add_particle(2 * kR - kOverlap, 0.0, kR, 2600.0);
  p.world.add_bond(p.a, p.b, make_bond_properties(kR, kR, kModulus, kKappa, 1.0, 1e9, shear_strength, 0.0));
  return p;
}

/// Imposes positions and velocities (b at y = vt·t, approaching at va), then steps once.
void step_imposed(Pair& p, double va, double vt) {
  World& w = p.world;
  Particles& P = w.particles();
  const auto ia = w.index_of(p.a), ib = w.index_of(p.b);
  P.x[ia] = 0; P.y[ia] = 0; P.vx[ia] = 0; P.vy[ia] = 0; P.omega[ia] = 0;
  P.x[ib] = 2 * kR - kOverlap; P.y[ib] = 0; P.vx[ib] = -va; P.vy[ib] = vt; P.omega[ib] = 0;
  w.step();
}
}  // namespace

TEST(BondedPair, ContactAndBondForcesAddOnThePair) {
  Pair p = bonded_overlapping_pair(1e9);
  const double va = 0.01, vt = 0.02;  // m/s: b approaches a and slides along +y
  step_imposed(p, va, vt);
  const World& w = p.world;
  const Particles& P = w.particles();
  const auto ia = w.index_of(p.a), ib = w.index_of(p.b);
  // The laws by hand: the contact (k_n = E_c for equal disks), the bond's first increment.
  ContactCoefficients c;
  c.kn = kModulus;
  c.ks = kModulus / kKappa;
  c.friction = kFriction;
  const ContactResponse contact = linear_contact(kOverlap, -va, vt, 0.0, c, kDt);
  const BondForces bond =
      update_bond({}, make_bond_properties(kR, kR, kModulus, kKappa, 1.0, 1e9, 1e9, 0.0), -va, vt, 0.0, kDt);
  ASSERT_GT(contact.normal, 0.0);
  ASSERT_GT(bond.normal, 0.0);  // approaching: the bond is compressed too
  const double fx = -(contact.normal + bond.normal), fy = contact.shear + bond.shear;
  EXPECT_NEAR(P.fx[ia], fx, 1e-12 * std::fabs(fx));
  EXPECT_NEAR(P.fy[ia], fy, 1e-12 * std::fabs(fy));
  EXPECT_NEAR(P.torque[ia], kR * fy, 1e-12 * std::fabs(kR * fy));
  // Newton's third law on the pair.
  EXPECT_EQ(P.fx[ib], -P.fx[ia]);
  EXPECT_EQ(P.fy[ib], -P.fy[ia]);
  EXPECT_EQ(w.contact_count(), 1u);
  EXPECT_EQ(w.bond_count(), 1u);
  EXPECT_EQ(w.verlet_pair_count(), 1u) << "the bonded pair is listed once, as a near pair";
}

TEST(BondedPair, ContactShearStateOutlivesTheBondAndTheNextRebuild) {
  // The bond (τ̄_c = 5 MPa: |F̄_s| = τ̄_c A = 1e4 N/m after ~500 steps) breaks in shear long before
  // the contact's spring reaches its cap μ k_n δ = 2.5e4 N/m (~1250 steps at 20 N/m per step).
  Pair p = bonded_overlapping_pair(5e6);
  const double vt = 1.0, cap = kFriction * kModulus * kOverlap;
  for (int s = 0; s < 2000; ++s) step_imposed(p, 0.0, vt);
  ASSERT_EQ(p.world.broken_bonds().size(), 1u);
  EXPECT_EQ(p.world.broken_bonds()[0].mode, BondFailure::Shear);
  EXPECT_EQ(p.world.bond_count(), 0u);
  const long rebuilds = p.world.rebuild_count();
  auto fy_on_a = [&] { return p.world.particles().fy[p.world.index_of(p.a)]; };
  EXPECT_NEAR(fy_on_a(), cap, 1e-9 * cap) << "the contact slides at its cap after the bond broke";
  p.world.request_rebuild();  // the broken bond leaves, the pair enters the Verlet list
  step_imposed(p, 0.0, vt);
  EXPECT_GT(p.world.rebuild_count(), rebuilds);
  EXPECT_NEAR(fy_on_a(), cap, 1e-9 * cap) << "the contact's shear state was lost at the rebuild";
  EXPECT_EQ(p.world.verlet_pair_count(), 1u);
  EXPECT_EQ(p.world.contact_count(), 1u);
}

TEST(BondedPair, BondingOnePairTwiceIsRefused) {
  // Two bonds on one pair would carry its contact twice.
  Pair p = bonded_overlapping_pair(1e9);
  p.world.add_bond(p.b, p.a, make_bond_properties(kR, kR, kModulus, kKappa, 1.0, 1e9, 1e9, 0.0));
  try {
    p.world.prepare();
    FAIL() << "a doubly bonded pair was accepted";
  } catch (const drillsim::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("bonded twice"), std::string::npos) << e.what();
  }
}
