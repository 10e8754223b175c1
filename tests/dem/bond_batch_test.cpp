// The batched intact-bond law (engine/bond_batch.hpp) is the scalar bonded pair's law for an intact
// bond, bit for bit, in every instruction set it is compiled for: pair_kinematics<Quotient>, then
// linear_contact with the pair's cached k_n, c_n where the disks overlap, update_bond and
// bond_dashpot (bond_law.hpp) — on pairs that overlap, sit apart (the bond stretched), sit exactly
// at R_i + R_j or on one point, with bonds far from and close to their strength; and its flag says
// "the result stands" exactly when surely_intact holds and the pair's contact did not just end.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "cutter_dem/engine/bond_batch.hpp"
#include "cutter_dem/engine/bond_law.hpp"
#include "cutter_dem/engine/contact_law.hpp"
#include "cutter_dem/engine/pair_kinematics.hpp"

using namespace drillsim::dem;

namespace {

struct Case {
  std::vector<double> x, y, vx, vy, omega, radius, mass, inv_mass, inv_inertia, shear;
  std::vector<std::uint32_t> bi, bj;
  std::vector<PairCoefficients> coef;
  std::vector<BondProperties> props;
  std::vector<BondForces> forces;
};

/// n bonded pairs of disks (radius 1 mm ± 30 %) at separations from 0.95 to 1.05 of R_i + R_j (every
/// 13th exactly at R_i + R_j, every 29th on one point), random velocities and spins, contact shear
/// springs (zero for every 5th) and bond forces from 0 to 1.3 times the bond's strengths.
Case random_bonds(std::size_t n, const ContactModel& m) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Case c;
  for (std::size_t k = 0; k < n; ++k) {
    const double ri = 1e-3 * (0.7 + 0.6 * u(rng)), rj = 1e-3 * (0.7 + 0.6 * u(rng));
    const double a = 2.0 * M_PI * u(rng), sep = k % 13 == 0 ? 1.0 : k % 29 == 0 ? 0.0 : 0.95 + 0.1 * u(rng);
    const double xi = u(rng), yi = u(rng);
    const double dx = k % 13 == 0 ? ri + rj : sep * (ri + rj) * std::cos(a);
    const double dy = k % 13 == 0 ? 0.0 : sep * (ri + rj) * std::sin(a);
    for (double r : {ri, rj}) {
      const double mass = 2620.0 * M_PI * r * r;
      c.radius.push_back(r);
      c.mass.push_back(mass);
      c.inv_mass.push_back(1.0 / mass);
      c.inv_inertia.push_back(1.0 / (0.5 * mass * r * r));
      c.vx.push_back(u(rng) - 0.5);
      c.vy.push_back(u(rng) - 0.5);
      c.omega.push_back(1e3 * (u(rng) - 0.5));
    }
    c.x.push_back(xi); c.y.push_back(yi);
    c.x.push_back(xi + dx); c.y.push_back(yi + dy);
    c.bi.push_back(static_cast<std::uint32_t>(2 * k));
    c.bj.push_back(static_cast<std::uint32_t>(2 * k + 1));
    const ContactCoefficients cc = contact_coefficients(m, ri, rj, c.mass[2 * k], c.mass[2 * k + 1]);
    c.coef.push_back({cc.kn, cc.cn});
    const double cap = m.friction * cc.kn * (ri + rj) * 0.05;
    c.shear.push_back(k % 5 == 0 ? 0.0 : (2.0 * u(rng) - 1.0) * 2.0 * cap);
    const BondProperties p = make_bond_properties(ri, rj, 30e9, 2.5, 1.0, 20e6, 40e6, 0.5);
    c.props.push_back(p);
    const double level = 1.3 * u(rng);
    c.forces.push_back({(2.0 * u(rng) - 1.0) * level * p.tensile_strength * p.area,
                        (2.0 * u(rng) - 1.0) * level * p.cohesion * p.area,
                        (2.0 * u(rng) - 1.0) * level * p.tensile_strength * p.inertia / p.radius});
  }
  return c;
}

void expect_bits(double scalar, double batch, const char* isa, const char* what, std::size_t b) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(scalar), std::bit_cast<std::uint64_t>(batch))
      << isa << ": " << what << " of bond " << b << ": scalar " << scalar << ", batch " << batch;
}

/// Checks bonds [first, first + n) of a case against the scalar law; returns how many were flagged ok.
std::size_t check_against_scalar_law(const ContactModel& m, double beta, bool track) {
  const double dt = 1e-7;
  const std::size_t first = 3, n = kBondBatch - 5;  // a batch that does not start at 0 and is not full
  const Case c = random_bonds(first + n, m);
  const BondBatchInput in{c.x.data(),     c.y.data(),      c.vx.data(),       c.vy.data(),
                          c.omega.data(), c.radius.data(), c.mass.data(),     c.inv_mass.data(),
                          c.inv_inertia.data(), c.bi.data(), c.bj.data(),     c.coef.data(),
                          c.shear.data(), c.props.data(),  c.forces.data()};
  BondBatchLaw law;
  law.inv_stiffness_ratio = 1.0 / m.stiffness_ratio;
  law.friction = m.friction;
  law.shear_damping_ratio = m.shear_damping_ratio;
  law.bond_damping_ratio = beta;
  law.dt = dt;
  law.track = track;
  int ran = 0;
  std::size_t ok_count = 0;
  for (const char* isa : {"sse2", "avx2", "avx512"}) {
    BondBatchOutput out;
    if (!intact_bond_forces_with(isa, in, law, first, n, out)) continue;
    ++ran;
    ok_count = 0;
    for (std::size_t s = 0; s < n; ++s) {
      const std::size_t b = first + s;
      const std::uint32_t i = c.bi[b], j = c.bj[b];
      const double dx = c.x[j] - c.x[i], dy = c.y[j] - c.y[i], d2 = dx * dx + dy * dy;
      const double ri = c.radius[i], rj = c.radius[j], rs = ri + rj;
      const bool touching = d2 < rs * rs;
      const PairKinematics k = pair_kinematics<NormalRounding::Quotient>(
          dx, dy, d2, c.vx[j] - c.vx[i], c.vy[j] - c.vy[i], c.omega[i] * ri + c.omega[j] * rj);
      double normal = 0.0, shear = 0.0, spring = c.shear[b], slip = 0.0, dash_contact = 0.0, dash_bond = 0.0;
      if (touching) {
        ContactCoefficients cc;
        cc.kn = c.coef[b].kn;
        cc.ks = cc.kn * (1.0 / m.stiffness_ratio);
        cc.friction = m.friction;
        cc.cn = c.coef[b].cn;
        if (m.shear_damping_ratio > 0.0) {
          const double mi = c.mass[i], mj = c.mass[j], meff = mi * mj / (mi + mj);
          cc.cs = 2.0 * m.shear_damping_ratio * std::sqrt(meff * cc.ks);
        }
        const ContactResponse r = linear_contact(rs - k.d, k.vn, k.vt, c.shear[b], cc, dt);
        normal = r.normal;
        shear = r.shear;
        spring = r.shear_spring;
        slip = r.slip_energy;
        dash_contact = r.dashpot_energy;
      }
      const double omega_rel = c.omega[j] - c.omega[i];
      const BondForces f = update_bond(c.forces[b], c.props[b], k.vn, k.vt, omega_rel, dt);
      normal += f.normal;
      shear += f.shear;
      double moment = f.moment;
      if (beta > 0.0) {
        const BondDashpot dp = bond_dashpot(c.props[b], beta, 1.0 / (c.inv_mass[i] + c.inv_mass[j]),
                                            1.0 / (c.inv_inertia[i] + c.inv_inertia[j]), k.vn, k.vt, omega_rel, dt);
        normal += dp.forces.normal;
        shear += dp.forces.shear;
        moment += dp.forces.moment;
        dash_bond = dp.energy;
      }
      const bool ok = surely_intact(f, c.props[b]) && !(!touching && c.shear[b] != 0.0);
      EXPECT_EQ(ok, out.ok[s] != 0) << isa << ": flag of bond " << b;
      ok_count += out.ok[s] != 0;
      expect_bits(-normal * k.nx + shear * k.tx, out.fx[s], isa, "fx", b);
      expect_bits(-normal * k.ny + shear * k.ty, out.fy[s], isa, "fy", b);
      expect_bits(ri * shear + moment, out.ti[s], isa, "ti", b);
      expect_bits(rj * shear - moment, out.tj[s], isa, "tj", b);
      expect_bits(spring, out.spring[s], isa, "contact shear spring", b);
      expect_bits(f.normal, out.normal[s], isa, "bond normal force", b);
      expect_bits(f.shear, out.shear[s], isa, "bond shear force", b);
      expect_bits(f.moment, out.moment[s], isa, "bond moment", b);
      if (track) {
        expect_bits(slip, out.slip[s], isa, "contact slip energy", b);
        expect_bits(dash_contact, out.dash_contact[s], isa, "contact dashpot energy", b);
        expect_bits(dash_bond, out.dash_bond[s], isa, "bond dashpot energy", b);
      }
    }
  }
  EXPECT_GE(ran, 1);  // the baseline always runs
  return ok_count;
}

}  // namespace

TEST(BondBatch, GivesTheScalarBondedPairsBitsWithoutDashpots) {
  ContactModel m;
  m.modulus = 30e9;
  m.stiffness_ratio = 2.5;
  m.friction = 0.5;
  for (bool track : {false, true}) {
    const std::size_t ok = check_against_scalar_law(m, 0.0, track);
    // the case mixes bonds that surely hold with bonds near their strength, and ended contacts
    EXPECT_GT(ok, kBondBatch / 4);
    EXPECT_LT(ok, kBondBatch - 5 - kBondBatch / 8);
  }
}

TEST(BondBatch, GivesTheScalarBondedPairsBitsWithContactAndBondDashpots) {
  ContactModel m;
  m.modulus = 30e9;
  m.stiffness_ratio = 2.5;
  m.friction = 0.6;
  m.normal_damping_ratio = 0.2;
  m.shear_damping_ratio = 0.1;
  for (bool track : {false, true}) check_against_scalar_law(m, 0.15, track);
}
