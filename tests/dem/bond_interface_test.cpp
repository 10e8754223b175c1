// A broken bond's faces (bond_interface.hpp): the no-tension interface law against the integral of
// the clipped linear stress, its forces as derivatives of its energy, the friction cap; in a world,
// faces resist the rolling a bare disk contact allows, carry no tension, part at the opening limit,
// and keep the energy account closed while bonds break into them.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config.hpp"
#include "core/error.hpp"
#include "cutter_dem/engine/bond_interface.hpp"
#include "cutter_dem/material/material_config.hpp"
#include "cutter_dem/ucs/calibration_config.hpp"
#include "dem_test_util.hpp"

using namespace drillsim::dem;

namespace {
BondProperties unit_bond() {
  // Two 1 mm grains, λ̄ 1: R̄ 1 mm, Ē_c 50 GPa.
  return make_bond_properties(1e-3, 1e-3, 50e9, 2.5, 1.0, 20e6, 40e6, 0.0);
}

/// N and M by the midpoint rule on the clipped stress σ⁺(s) = max(0, F̄/A + M̄ s/I).
InterfaceLoad quadrature(double fn, double m, const BondProperties& p) {
  const int n = 200000;
  const double h = 2.0 * p.radius / n;
  InterfaceLoad q;
  for (int k = 0; k < n; ++k) {
    const double s = -p.radius + (k + 0.5) * h;
    const double sigma = std::max(0.0, fn / p.area + m * s / p.inertia);
    q.normal += sigma * h;
    q.moment += sigma * s * h;
  }
  return q;
}
}  // namespace

TEST(BondInterfaceLaw, AWholeFaceInCompressionCarriesTheIntactBondsForceAndMoment) {
  const BondProperties p = unit_bond();
  // |M̄| R̄/I < F̄/A: no edge opens.
  const double fn = 1e4, m = 0.5 * fn / p.area * p.inertia / p.radius;
  for (double sign : {1.0, -1.0}) {
    const InterfaceLoad l = interface_load(fn, sign * m, p);
    EXPECT_NEAR(l.normal, fn, 1e-12 * fn);
    EXPECT_NEAR(l.moment, sign * m, 1e-12 * m);
  }
}

TEST(BondInterfaceLaw, AFaceInTensionCarriesNothing) {
  const BondProperties p = unit_bond();
  const InterfaceLoad l = interface_load(-1e4, 0.0, p);
  EXPECT_EQ(l.normal, 0.0);
  EXPECT_EQ(l.moment, 0.0);
  EXPECT_GT(interface_opening(-1e4, 0.0, p), 0.0);
  EXPECT_EQ(interface_normal_energy(-1e4, 0.0, p), 0.0);
}

TEST(BondInterfaceLaw, APartlyOpenFaceCarriesTheIntegralOfItsCompressiveStress) {
  const BondProperties p = unit_bond();
  // Bending large enough to open one edge, with net compression and with net tension.
  for (double fn : {1e4, -3e3}) {
    for (double m : {4e-3 * 1e4, -4e-3 * 1e4}) {
      const InterfaceLoad l = interface_load(fn, m, p), q = quadrature(fn, m, p);
      ASSERT_GT(std::fabs(m) / p.inertia * p.radius, std::fabs(fn) / p.area);  // one edge open
      EXPECT_NEAR(l.normal, q.normal, 1e-6 * std::fabs(q.normal) + 1e-9);
      EXPECT_NEAR(l.moment, q.moment, 1e-6 * std::fabs(q.moment) + 1e-12);
      EXPECT_LT(std::fabs(l.moment), l.normal * p.radius + 1e-12);  // the resultant stays on the face
      EXPECT_LT(interface_opening(fn, m, p), 0.0);                  // its closed edge is in compression
    }
  }
}

TEST(BondInterfaceLaw, ItsForceAndMomentAreTheDerivativesOfItsEnergy) {
  const BondProperties p = unit_bond();
  // F̄ = k̄_nA u and M̄ = k̄_nI θ: N = ∂W/∂u, M = ∂W/∂θ (central differences).
  for (double fn : {1e4, -3e3}) {
    const double m = 4e-3 * 1e4;
    const double du = 1e-6 * std::fabs(fn) / p.kn_area, dth = 1e-6 * std::fabs(m) / p.kn_inertia;
    const double dW_du = (interface_normal_energy(fn + p.kn_area * du, m, p) -
                          interface_normal_energy(fn - p.kn_area * du, m, p)) / (2.0 * du);
    const double dW_dth = (interface_normal_energy(fn, m + p.kn_inertia * dth, p) -
                           interface_normal_energy(fn, m - p.kn_inertia * dth, p)) / (2.0 * dth);
    const InterfaceLoad l = interface_load(fn, m, p);
    EXPECT_NEAR(dW_du, l.normal, 1e-5 * l.normal);
    EXPECT_NEAR(dW_dth, l.moment, 1e-5 * std::fabs(l.moment));
  }
  // Fully closed, the energy is the intact bond's.
  BondForces f;
  f.normal = 1e4;
  f.moment = 1.0;
  EXPECT_NEAR(interface_energy(f, p), bond_strain_energy(f, p), 1e-12 * bond_strain_energy(f, p));
}

TEST(BondInterfaceLaw, TheShearOfItsFacesIsCappedByTheirFrictionAndTheSlipIsBooked) {
  const BondProperties p = unit_bond();
  const double normal = 1e4, mu = 0.5, dt = 1e-7;
  const InterfaceShear stick = interface_shear(0.0, normal, 1e-3, dt, p, mu);
  EXPECT_NEAR(stick.shear, p.ks_area * 1e-3 * dt, 1e-15);
  EXPECT_EQ(stick.slip_energy, 0.0);
  const InterfaceShear slide = interface_shear(0.9 * mu * normal, normal, 10.0, dt, p, mu);
  EXPECT_DOUBLE_EQ(slide.shear, mu * normal);
  const double trial = 0.9 * mu * normal + p.ks_area * 10.0 * dt;
  EXPECT_NEAR(slide.slip_energy, (trial - mu * normal) * mu * normal / p.ks_area, 1e-12);
  EXPECT_EQ(interface_shear(123.0, 0.0, 1.0, dt, p, mu).shear, 0.0);  // open faces hold no shear
}

namespace {
/// Two 1 mm grains side by side, just touching, joined by faces (or by nothing but their contact).
/// `density` large makes them move as their velocities are set (the forces barely change them).
World pair_world(bool faces, double density) {
  WorldSettings s;
  s.fixed_timestep = 2e-8;
  World w(s);
  ContactModel c;
  c.modulus = 50e9;
  c.stiffness_ratio = 2.5;
  c.friction = 0.5;
  w.set_contact_model(c);
  BondInterfaceModel m;
  m.enabled = true;
  m.friction = 0.5;
  w.set_bond_interface(m);
  const ParticleId a = w.add_particle(0.0, 0.0, 1e-3, density);
  const ParticleId b = w.add_particle(2e-3, 0.0, 1e-3, density);
  if (faces) w.add_interface(a, b, unit_bond());
  return w;
}
}  // namespace

TEST(BondInterfaceWorld, FacesUnderCompressionResistTheRollingThatABareContactAllows) {
  // Press the pair together by 40 nm, then roll the grains in opposite senses (ω_b = −ω_a: the
  // contact points move together, so the bare contact's friction sees no slip and resists nothing)
  // through 4·10⁻⁴ rad, ten times the rotation that opens one edge of the faces.
  const BondProperties p = unit_bond();
  double moment[2];
  for (int faces = 0; faces < 2; ++faces) {
    World w = pair_world(faces == 1, 1e15);
    Particles& P = w.particles();
    P.vx[0] = 1e-3;
    P.vx[1] = -1e-3;
    w.run(1000);  // closes 2 · 1 mm/s · 20 µs = 40 nm
    P.vx[0] = P.vx[1] = 0.0;
    P.omega[0] = -10.0;
    P.omega[1] = 10.0;
    w.run(1000);  // relative rotation 20 rad/s · 20 µs = 4e-4 rad
    moment[faces] = P.torque[0];  // on a, whose spin is negative: a resisting moment is positive
  }
  const double fn = p.kn_area * 4e-8;                          // the faces' F̄_n
  const double opens = fn / p.area * p.inertia / p.radius;     // the moment at which an edge opens
  EXPECT_GT(moment[1], opens) << "faces should resist the rolling beyond the moment that opens an edge";
  EXPECT_LT(std::fabs(moment[0]), 1e-6 * opens) << "a bare disk contact does not resist rolling";
}

TEST(BondInterfaceWorld, FacesCarryNoTensionAndPartPastTheOpeningLimit) {
  World w = pair_world(true, 2650.0);
  Particles& P = w.particles();
  w.prepare();
  ASSERT_EQ(w.interface_count(), 1u);
  P.vx[0] = -0.5;  // pulled apart at 1 m/s
  P.vx[1] = 0.5;
  w.run(3000);  // 60 µm apart, short of the limit 0.1 R̄ = 100 µm
  EXPECT_EQ(w.interface_count(), 1u);
  EXPECT_EQ(P.vx[1] - P.vx[0], 1.0) << "open faces pulled the grains back";
  w.run(3000);  // 120 µm: parted
  EXPECT_EQ(w.interface_count(), 0u);
}

TEST(BondInterfaceWorld, TheEnergyAccountClosesWhileBondsBreakIntoFaces) {
  World w = test_worlds::random_cluster(400, 13);
  w.settings().local_damping = 0.3;
  w.settings().track_energy = true;
  w.settings().gravity_y = -9.81;
  BondInterfaceModel m;
  m.enabled = true;
  m.friction = 0.5;
  w.set_bond_interface(m);
  w.prepare();
  test_worlds::bond_touching_pairs(w, 5e9, 3e6);
  w.walls()[2].motion = WallMotion::Velocity;
  w.walls()[2].vy = -1.0;
  w.run(3000);
  const EnergyAccount e = w.energy();
  ASSERT_GT(w.broken_bonds().size(), 10u);
  ASSERT_GT(w.interface_count(), 5u);
  EXPECT_GT(e.broken_bonds, 0.0);
  const double scale = e.input() + e.initial_stored;
  EXPECT_LT(std::fabs(e.imbalance()) / scale, 0.03)
      << "stored " << e.stored() << " initial " << e.initial_stored << " in " << e.input() << " out "
      << e.dissipated();
}

namespace {
/// The message of the InputError that reading `yaml` as a material raises, or "" when none does.
std::string material_error(const std::string& yaml) {
  try {
    const drillsim::Config c = drillsim::Config::parse(yaml, "rock.yaml");
    read_material(c);
    c.finish();
  } catch (const drillsim::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(BondInterfaceConfig, TheFacesKeysAreReadOnlyWithAfterBreakInterfaceAndABadValueNamesItsKey) {
  using drillsim::Config;
  const Material off = read_material(Config::parse("name: x\n"));
  EXPECT_FALSE(off.broken_interface);
  const Material on = read_material(Config::parse(
      "contact: {friction: 0.6}\nbond: {after_break: interface, slit_fraction: 0.2}\n"));
  EXPECT_TRUE(on.broken_interface);
  EXPECT_DOUBLE_EQ(on.interface_friction, 0.6);  // the grains' friction unless stated
  EXPECT_DOUBLE_EQ(on.interface_opening_limit, 0.1);
  EXPECT_DOUBLE_EQ(on.slit_fraction, 0.2);
  EXPECT_NE(material_error("bond: {slit_fraction: 0.2}\n").find("bond.slit_fraction"), std::string::npos)
      << "a faces key without after_break: interface is an unknown key";
  EXPECT_NE(material_error("bond: {after_break: faces}\n").find("bond.after_break"), std::string::npos);
  EXPECT_NE(material_error("bond: {after_break: interface, slit_fraction: 1}\n").find("bond.slit_fraction"),
            std::string::npos);
  EXPECT_NE(material_error("bond: {after_break: interface, interface_opening_limit: 0}\n")
                .find("bond.interface_opening_limit"),
            std::string::npos);
}

TEST(BondInterfaceConfig, ACalibratedMaterialFileCarriesTheFacesAsTheyWereRead) {
  using drillsim::Config;
  const Material m = read_material(Config::parse(
      "bond: {after_break: interface, interface_friction: 0.7, interface_opening_limit: 0.2, slit_fraction: 0.3}\n"));
  const Material back = read_material(Config::parse(material_yaml(m)));
  EXPECT_TRUE(back.broken_interface);
  EXPECT_DOUBLE_EQ(back.interface_friction, 0.7);
  EXPECT_DOUBLE_EQ(back.interface_opening_limit, 0.2);
  EXPECT_DOUBLE_EQ(back.slit_fraction, 0.3);
  EXPECT_FALSE(read_material(Config::parse(material_yaml(read_material(Config::parse("name: x\n"))))).broken_interface);
}
