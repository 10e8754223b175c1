// With the linear cutter law d = F/(ζ ε), h = ε d = F/ζ the bit's ROP, torque and MSE follow in
// closed form; the model must reproduce them.
#include <gtest/gtest.h>

#include <numbers>

#include "bit_model/bit_model.hpp"
#include "bit_model/layout_generator.hpp"
#include "bit_model/settled_share.hpp"
#include "bit_test_util.hpp"

using namespace bit_test;

TEST(LinearLawClosedForm, SingleRingOfIdenticalCutters) {
  // 5 cutters of 10 mm at r = 25 mm on a 50 mm bit; 50 rings of 1 mm align with the annulus [20, 30] mm.
  const int n = 5;
  const double w = 10e-3, r = 25e-3, R = 50e-3;
  BitModelOptions o;
  o.rings = 50;
  BitModel m(ring_of_cutters(n, r, w, R), one_table(linear_table()), o);
  for (double W : {5e3, 20e3, 60e3}) {
    for (double N : {60.0, 150.0}) {
      const OperatingPoint op{W, N, 0.0};
      const BitState s = m.evaluate(op, m.as_loaded_forces(W));
      const double f = W / (n * w);             // force per unit width
      const double d = f / (zeta * eps0);       // depth per pass
      const double rop = n * d * w * 2 * std::numbers::pi * r * (N / 60) / (std::numbers::pi * R * R);
      const double tob = n * (f / zeta) * w * r;  // H_i r_i
      EXPECT_NEAR(s.rop, rop, 1e-12 * rop);
      EXPECT_NEAR(s.tob, tob, 1e-9 * tob);
      // Energy per unit volume of the linear law is ε: MSE_rotary = ε exactly.
      EXPECT_NEAR(s.mse_rotary, eps0, 1e-9 * eps0);
      // Each ring under the annulus advances n d per revolution.
      EXPECT_NEAR(s.ring_rop[22], n * d * N / 60, 1e-12);
      EXPECT_EQ(s.ring_rop[10], 0.0);
    }
  }
}

TEST(LinearLawClosedForm, UniformCoverageRopIsDepthPerPassTimesPassesTimesRevsPerSecond) {
  const double w = 13e-3;
  for (int passes : {1, 2, 3}) {
    BitModelOptions o;
    o.rings = 8 * 16;  // 16 rings per cutter width: ring edges on annulus edges
    BitModel m(tiled_face(8, w, passes), one_table(linear_table()), o);
    const double R = m.layout().bit_radius;
    const double W = 30e3, N = 120;
    const BitState s = m.evaluate({W, N, 0.0}, m.as_loaded_forces(W));
    const double f = W / (m.cutter_count() * w);
    const double d = f / (zeta * eps0);
    EXPECT_NEAR(s.rop, d * passes * N / 60, 1e-12 * s.rop) << passes;
    for (double v : s.ring_rop) EXPECT_NEAR(v, d * passes * N / 60, 1e-12 * s.rop);
    // Torque from the overlap integral: T = Σ_passes ∫_0^R h ρ dρ = passes h R²/2, h = f/ζ.
    const double tob = passes * (f / zeta) * R * R / 2;
    EXPECT_NEAR(s.tob, tob, 1e-9 * tob) << passes;
    EXPECT_EQ(m.rings().uncovered_rings(), 0u);
    EXPECT_EQ(m.rings().edge_only_rings(), 0u);
    for (int p : m.rings().passes) EXPECT_EQ(p, passes);
  }
}

TEST(LinearLawClosedForm, BhpRaisesSpecificEnergyAndMseFollowsIt) {
  const double kP = 2.0;
  BitModelOptions o;
  o.rings = 8 * 16;
  BitModel m(tiled_face(8, 13e-3, 2), one_table(linear_table(kP)), o);
  for (double P : {0.0, 20e6, 40e6}) {  // BHP nodes: 1/ε(P) is not linear between them
    const BitState s = m.evaluate({40e3, 100, P}, m.as_loaded_forces(40e3));
    EXPECT_NEAR(s.mse_rotary, eps0 + kP * P, 1e-9 * (eps0 + kP * P)) << P;
  }
}

TEST(MseTeale, EqualsTheFieldFormulaFromTheModelsOwnOutputs) {
  // WOB/A + 2πN·TOB/(A·ROP), N in rev/s, on a realistic generated bit and a non-linear table.
  LayoutGeneratorParams g;
  g.cutter_count = 45;
  BitModel m(generate_layout(g), one_table(nonlinear_table()));
  for (double W : {20e3, 80e3}) {
    for (double N : {60.0, 180.0}) {
      const OperatingPoint op{W, N, 15e6};
      const BitState s = m.evaluate(op, m.as_loaded_forces(W));
      const double A = std::numbers::pi * m.layout().bit_radius * m.layout().bit_radius;
      const double field = W / A + 2 * std::numbers::pi * (N / 60) * s.tob / (A * s.rop);
      EXPECT_NEAR(s.mse_teale, field, 1e-12 * field);
      EXPECT_NEAR(s.power, 2 * std::numbers::pi * N / 60 * s.tob, 1e-9 * s.power);
    }
  }
}

TEST(DetournayDefourny, SpecificEnergyAndDrillingStrengthFallOnTheCuttingLine) {
  // Pure cutting (no wear flat): E = 2·TOB/(a²·d) and S = WOB/(a·d), d = depth of cut per revolution,
  // lie on the cutting line E = S/ζ, at the point (ζ ε, ε) for the BHP's specific energy.
  const double kP = 1.5;
  BitModelOptions o;
  o.rings = 10 * 12;
  BitModel m(tiled_face(10, 12e-3, 3), one_table(linear_table(kP)), o);
  const double a = m.layout().bit_radius;
  for (double P : {0.0, 20e6, 40e6}) {  // on the table's BHP nodes, where d = F/(ζ ε(P)) is exact
    for (double W : {10e3, 50e3, 150e3}) {
      const OperatingPoint op{W, 90, P};
      const auto settled = settle_forces(m, op);
      const BitState s = m.evaluate(op, settled.forces);
      const double d = s.rop / (op.rpm / 60);
      const double E = 2 * s.tob / (a * a * d), S = W / (a * d);
      EXPECT_NEAR(E, S / zeta, 1e-9 * E) << "P " << P << " W " << W;
      EXPECT_NEAR(E, eps0 + kP * P, 1e-9 * E);
    }
  }
}
