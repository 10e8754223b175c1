// Dashpots in parallel with a bond (bond_law.hpp, bond_dashpot): a bonded pair set vibrating
// along its axis rings on undamped, and with dashpots β its energy decays as a damped
// oscillator's, exp(−2 β ω t) — the bonded rock's own dissipation of the dashpots damping kind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cutter_dem/engine/bond_law.hpp"
#include "cutter_dem/engine/world.hpp"

using namespace drillsim::dem;

namespace {
constexpr double kR = 1e-3, kModulus = 50e9, kDensity = 2600.0;

struct Ringing {
  double energy0 = 0, energy = 0;  // kinetic + strain at the start and after the run, J/m
  double time = 0, period = 0;     // s
};

/// A bonded pair of equal disks (a hair apart: the bond alone acts) set vibrating at ±0.1 m/s
/// along its axis, run for `steps` with bond dashpots β.
Ringing ring(double beta, long steps) {
  WorldSettings s;
  s.bond_damping_ratio = beta;
  s.track_energy = true;
  s.timestep_safety = 0.1;
  World w(s);
  ContactModel m;
  m.modulus = kModulus;
  w.set_contact_model(m);
  const ParticleId a = w.add_particle(0.0, 0.0, kR, kDensity);
  const ParticleId b = w.add_particle(2.0 * kR + 1e-7, 0.0, kR, kDensity);
  const BondProperties p = make_bond_properties(kR, kR, kModulus, 2.5, 1.0, 1e12, 1e12, 0.0);
  w.add_bond(a, b, p);
  w.particles().vx[w.index_of(a)] = -0.1;
  w.particles().vx[w.index_of(b)] = 0.1;
  Ringing r;
  r.period = 2.0 * M_PI * std::sqrt(0.5 * w.particles().mass[0] / p.kn_area);  // reduced mass m/2 on k̄_n A
  r.energy0 = w.energy().kinetic;
  w.run(steps);
  const EnergyAccount e = w.energy();
  r.energy = e.kinetic + e.bond_strain + e.contact_strain;
  r.time = w.time();
  return r;
}
}  // namespace

TEST(BondDashpot, BondedPairRingsOnWithoutAndDecaysAsADampedOscillatorWith) {
  const Ringing free = ring(0.0, 3000), damped = ring(0.02, 3000);
  const double expected = std::exp(-2.0 * 0.02 * (2.0 * M_PI / damped.period) * damped.time);
  std::printf("%.1f periods: undamped energy ratio %.4f, beta 0.02: %.4g (damped oscillator %.4g)\n",
              damped.time / damped.period, free.energy / free.energy0, damped.energy / damped.energy0, expected);
  // Undamped: no loss beyond the few % by which the half-step velocities of central differences
  // misstate the kinetic energy (measured 1.044 after 41 periods, no drift).
  EXPECT_NEAR(free.energy / free.energy0, 1.0, 0.05);
  EXPECT_NEAR(damped.energy / damped.energy0, expected, 0.15 * expected);  // measured 3.16e-5 against 3.05e-5
}
