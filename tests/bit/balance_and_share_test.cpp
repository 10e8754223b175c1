// Force balance (a symmetric bit has no lateral imbalance; removing a cutter leaves one pointing
// the right way), the settled share (sums to WOB, equalises the rings at least as well as the
// as-loaded share), and convergence in the number of rings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "bit_model/layout_generator.hpp"
#include "bit_model/operating_point.hpp"
#include "bit_model/settled_share.hpp"
#include "bit_model/stability.hpp"
#include "bit_test_util.hpp"

using namespace bit_test;

TEST(ForceBalance, SymmetricLayoutHasZeroImbalanceEvenWithSideRake) {
  for (double side : {0.0, 10.0 * std::numbers::pi / 180}) {
    BitModel m(ring_of_cutters(4, 30e-3, 13e-3, 50e-3, 0.3, side), one_table(nonlinear_table()));
    const OperatingPoint op{40e3, 120, 5e6};
    const BitState s = m.evaluate(op, m.as_loaded_forces(op.wob));
    const StabilityReport st = assess_stability(m, s, op.wob);
    EXPECT_LT(st.imbalance_fraction, 1e-12);
    EXPECT_LT(st.force_centre_offset, 1e-12);
    EXPECT_GT(s.tob, 0);
  }
}

TEST(ForceBalance, RemovingOneCutterLeavesTheImbalanceOppositeItsDrag) {
  // The four drags −H e_θ(θ_i) cancel; without cutter j the rest sum to +H' e_θ(θ_j), and the side
  // rake's inward pushes −H' tan λ e_r(θ_i) to +H' tan λ e_r(θ_j).
  const double side = 12.0 * std::numbers::pi / 180;
  BitLayout b = ring_of_cutters(4, 30e-3, 13e-3, 50e-3, 0.3, side);
  const double theta_j = b.cutters[2].angle;
  b.cutters.erase(b.cutters.begin() + 2);
  BitModel m(b, one_table(nonlinear_table()));
  const OperatingPoint op{30e3, 120, 5e6};
  const BitState s = m.evaluate(op, m.as_loaded_forces(op.wob));
  const StabilityReport st = assess_stability(m, s, op.wob);
  const double H = s.cutter_tangential[0];
  EXPECT_NEAR(s.cutter_tangential[1], H, 1e-12 * H);
  const double ex = -std::sin(theta_j) + std::tan(side) * std::cos(theta_j);
  const double ey = std::cos(theta_j) + std::tan(side) * std::sin(theta_j);
  EXPECT_NEAR(st.imbalance_x, H * ex, 1e-9 * H);
  EXPECT_NEAR(st.imbalance_y, H * ey, 1e-9 * H);
  EXPECT_NEAR(st.imbalance_fraction, H * std::hypot(ex, ey) / op.wob, 1e-12);
  // Vertical forces: three at 10 kN on r = 30 mm, the missing one's place leaves the centre of
  // force 10 mm from the axis on the other side.
  EXPECT_NEAR(st.force_centre_offset, 30e-3 / 3, 1e-12);
}

TEST(SettledShare, SumsToWobIsNonNegativeAndEqualisesRingsAtLeastAsWell) {
  LayoutGeneratorParams g;
  g.cutter_count = 48;
  g.blade_curvature = 2.0;
  BitModel m(generate_layout(g), one_table(nonlinear_table()));
  for (double W : {10e3, 60e3, 150e3}) {
    const OperatingPoint op{W, 120, 10e6};
    const PointReport r = analyse_operating_point(m, op, true);
    const double sum = std::accumulate(r.settle.forces.begin(), r.settle.forces.end(), 0.0);
    EXPECT_NEAR(sum, W, 1e-9 * W);
    for (double F : r.settle.forces) EXPECT_GE(F, 0.0);
    EXPECT_LE(r.settled_stability.ring_rop_cv, r.loaded_stability.ring_rop_cv + 1e-12) << W;
    EXPECT_LE(r.settle.objective, r.settle.objective_start);
    EXPECT_LT(r.settled_stability.ring_rop_cv, 0.8 * r.loaded_stability.ring_rop_cv) << W;
  }
}

TEST(SettledShare, EqualisesExactlyWhereALinearLawAllowsIt) {
  // Cutters of different widths tiling the face: an equal share per cutter gives the narrow
  // cutters more force per width and deeper cuts; the settled share gives every cutter the same
  // force per unit width, so every ring advances at the same rate.
  BitLayout b;
  b.name = "mixed widths";
  const std::vector<double> widths = {8e-3, 13e-3, 16e-3, 10e-3, 13e-3};
  double r = 0;
  for (std::size_t i = 0; i < widths.size(); ++i) {
    CutterDef c;
    c.radius = r + widths[i] / 2;
    c.angle = 1.3 * i;
    c.diameter = widths[i];
    b.cutters.push_back(c);
    r += widths[i];
  }
  b.bit_radius = r;
  BitModelOptions o;
  o.rings = 600;  // 0.1 mm rings: every width is a whole number of rings
  BitModel m(b, one_table(linear_table()), o);
  const OperatingPoint op{40e3, 100, 0};
  const PointReport rep = analyse_operating_point(m, op, true);
  EXPECT_GT(rep.loaded_stability.ring_rop_cv, 0.1);
  EXPECT_LT(rep.settled_stability.ring_rop_cv, 1e-6);
  for (std::size_t i = 0; i < widths.size(); ++i) {
    EXPECT_NEAR(rep.settle.forces[i], op.wob * widths[i] / r, 1e-6 * op.wob) << i;
  }
}

TEST(SettledShare, UnloadsACutterRatherThanGoNegative) {
  // Two cutters on the same annulus plus one alone on its own: the lone cutter's ring can only
  // match if it takes as much force as the pair together; the pair shares what is left.
  BitLayout b;
  b.bit_radius = 40e-3;
  b.cutters = {{"a", 10e-3, 0.0, 13e-3, 0, 0, 1, {}}, {"b", 10e-3, 3.0, 13e-3, 0, 0, 2, {}},
               {"c", 30e-3, 1.5, 13e-3, 0, 0, 3, {}}};
  BitModelOptions o;
  o.rings = 400;
  BitModel m(b, one_table(linear_table()), o);
  const auto res = settle_forces(m, {30e3, 100, 0}, {1e3, 1e3, 28e3});
  const double sum = res.forces[0] + res.forces[1] + res.forces[2];
  EXPECT_NEAR(sum, 30e3, 1e-6);
  for (double F : res.forces) EXPECT_GE(F, 0.0);
  EXPECT_NEAR(res.forces[0] + res.forces[1], res.forces[2], 1e-3 * 30e3);
}

TEST(RingCount, MoreRingsConverge) {
  LayoutGeneratorParams g;
  g.cutter_count = 40;
  BitLayout layout = generate_layout(g);
  // A centre cutter that crosses the axis (split into two half-cutters).
  layout.cutters.push_back({"centre", 2e-3, 210.0 * std::numbers::pi / 180, 13e-3, 0, 0, 1, {}});
  const OperatingPoint op{60e3, 120, 10e6};
  auto solve = [&](std::size_t K) {
    BitModelOptions o;
    o.rings = K;
    BitModel m(layout, one_table(nonlinear_table()), o);
    return m.evaluate(op, m.as_loaded_forces(op.wob));
  };
  const BitState ref = solve(12800);
  // The ring sums are midpoint rules over the annuli, with errors from the rings cut by annulus
  // edges: first order in Δρ at worst. Each fourfold refinement must cut the error at least
  // twofold until it reaches rounding level.
  double prev_rop = 0, prev_tob = 0;
  for (std::size_t K : {25u, 100u, 400u, 1600u}) {
    const BitState s = solve(K);
    const double e_rop = std::abs(s.rop / ref.rop - 1), e_tob = std::abs(s.tob / ref.tob - 1);
    if (K > 25) {
      EXPECT_LT(e_rop, std::max(0.5 * prev_rop, 1e-6)) << K;
      EXPECT_LT(e_tob, std::max(0.5 * prev_tob, 1e-6)) << K;
    }
    prev_rop = e_rop;
    prev_tob = e_tob;
  }
  EXPECT_LT(prev_rop, 1e-6);
  EXPECT_LT(prev_tob, 1e-6);
}
