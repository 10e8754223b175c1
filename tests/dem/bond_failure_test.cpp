// Parallel bonds break in tension when σ_max = −F_n/A + |M|R̄/I reaches σ̄_c (a tensile crack),
// in shear when |F_s|/A reaches τ̄_c (a shear crack), and in bending through the moment term.
#include <gtest/gtest.h>

#include <cmath>

#include "cutter_dem/engine/bond_law.hpp"
#include "cutter_dem/engine/world.hpp"

using namespace drillsim::dem;

namespace {
constexpr double kR = 1e-3, kSigma = 50e6, kTau = 80e6;

// Two touching, bonded disks. Kinematics are imposed each step (velocities set before stepping)
// and the run stops at the first crack, returning the largest stresses seen before it.
struct Result {
  bool broke = false;
  BrokenBond crack;
  double sigma_before = 0, tau_before = 0;
};

Result load_bond(double vn, double vt, double spin) {
  WorldSettings s;
  s.fixed_timestep = 1e-9;
  World w(s);
  ContactModel m;
  m.modulus = 50e9;
  w.set_contact_model(m);
  const auto a = w.add_particle(0.0, 0.0, kR, 2600.0);
  const auto b = w.add_particle(2 * kR, 0.0, kR, 2600.0);
  w.add_bond(a, b, make_bond_properties(kR, kR, 50e9, 2.5, 1.0, kSigma, kTau, 0.0));
  Result r;
  for (int step = 0; step < 2000000 && !r.broke; ++step) {
    Particles& P = w.particles();
    const auto ia = w.index_of(a), ib = w.index_of(b);
    P.vx[ia] = 0; P.vy[ia] = 0; P.omega[ia] = -spin;
    P.vx[ib] = vn; P.vy[ib] = vt; P.omega[ib] = spin;
    P.fx[ia] = P.fy[ia] = P.torque[ia] = 0;
    const auto bonds = w.bonds();
    if (!bonds.empty()) {
      r.sigma_before = bond_max_tensile_stress(bonds[0].forces, bonds[0].props);
      r.tau_before = bond_max_shear_stress(bonds[0].forces, bonds[0].props);
    }
    w.step();
    // keep the kinematics imposed: undo the dynamics of this step
    if (!w.broken_bonds().empty()) { r.broke = true; r.crack = w.broken_bonds()[0]; }
  }
  return r;
}
}  // namespace

TEST(BondFailure, CriterionIsTensileAtSigmaCAndShearAtTauC) {
  const BondProperties p = make_bond_properties(kR, kR, 50e9, 2.5, 1.0, kSigma, kTau, 0.0);
  EXPECT_DOUBLE_EQ(p.area, 2 * kR);
  EXPECT_DOUBLE_EQ(p.inertia, 2.0 / 3.0 * kR * kR * kR);
  EXPECT_EQ(bond_failure({-0.99 * kSigma * p.area, 0, 0}, p), BondFailure::None);
  EXPECT_EQ(bond_failure({-1.0 * kSigma * p.area, 0, 0}, p), BondFailure::Tensile);
  EXPECT_EQ(bond_failure({0, 0.99 * kTau * p.area, 0}, p), BondFailure::None);
  EXPECT_EQ(bond_failure({0, -1.0 * kTau * p.area, 0}, p), BondFailure::Shear);
  // bending alone: |M| R̄ / I = σ̄_c
  EXPECT_EQ(bond_failure({0, 0, 0.99 * kSigma * p.inertia / p.radius}, p), BondFailure::None);
  EXPECT_EQ(bond_failure({0, 0, -kSigma * p.inertia / p.radius}, p), BondFailure::Tensile);
  // compression does not break in tension
  EXPECT_EQ(bond_failure({10 * kSigma * p.area, 0, 0}, p), BondFailure::None);
}

TEST(BondFailure, FrictionAngleRaisesShearStrengthUnderCompression) {
  const BondProperties p = make_bond_properties(kR, kR, 50e9, 2.5, 1.0, kSigma, kTau, std::tan(0.5));
  const double sn = 20e6;  // compressive
  EXPECT_EQ(bond_failure({sn * p.area, 1.05 * kTau * p.area, 0}, p), BondFailure::None);
  EXPECT_EQ(bond_failure({sn * p.area, (kTau + sn * std::tan(0.5)) * p.area, 0}, p), BondFailure::Shear);
}

TEST(BondFailure, PullingApartBreaksInTensionAtTensileStrength) {
  const Result r = load_bond(1.0, 0.0, 0.0);
  ASSERT_TRUE(r.broke);
  EXPECT_EQ(r.crack.mode, BondFailure::Tensile);
  EXPECT_NEAR(r.sigma_before / kSigma, 1.0, 1e-3);
  EXPECT_NEAR(r.crack.x, kR, 1e-6);  // midpoint between the two surfaces
  EXPECT_EQ(r.crack.a + r.crack.b, 1u);
}

TEST(BondFailure, SlidingBreaksInShearAtShearStrength) {
  const Result r = load_bond(0.0, 1.0, 0.0);
  ASSERT_TRUE(r.broke);
  EXPECT_EQ(r.crack.mode, BondFailure::Shear);
  EXPECT_NEAR(r.tau_before / kTau, 1.0, 1e-3);
}

TEST(BondFailure, BendingBreaksInTensionThroughTheMoment) {
  const Result r = load_bond(0.0, 0.0, 1000.0);  // counter-rotation bends the bond, no net shear
  ASSERT_TRUE(r.broke);
  EXPECT_EQ(r.crack.mode, BondFailure::Tensile);
  EXPECT_NEAR(r.sigma_before / kSigma, 1.0, 1e-3);
  EXPECT_LT(r.tau_before, 0.05 * kTau);
}
