// A bit on a table made from scratches (decision 102): the look-ups whose force per width is below
// the shallowest scratch's thrust read the table's line from the origin (an assumption); they are
// counted with their share of the bit's work and said as a warning, and the floor at a BHP is the
// largest over the speeds of the shallowest thrust, linear in BHP between the table's pressures.
#include <gtest/gtest.h>

#include <string>

#include "bit_model/bit_notes.hpp"
#include "bit_model/figure_interval.hpp"
#include "bit_model/operating_point.hpp"
#include "bit_test_util.hpp"
#include "core/summary.hpp"

using namespace bit_test;

namespace {
// The linear test law with the scratches it would have come from: two depths; the shallowest
// thrust is 100 kN/m + 100 kN/m per 20 MPa + 10 kN/m per speed node.
SurrogateTable scratch_made_table() {
  SurrogateTable t = linear_table();
  ScratchSource src;
  src.depth_m = {1e-3, 2e-3};
  const std::size_t nV = t.axis(table_axis::speed).size(), nP = t.axis(table_axis::bhp).size();
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t l = 0; l < nV; ++l)
      for (std::size_t m = 0; m < nP; ++m) {
        const double shallow = 100e3 + 100e3 * static_cast<double>(m) + 10e3 * static_cast<double>(l);
        src.thrust_N_per_m.push_back(i == 0 ? shallow : 2 * shallow);
        src.thrust_std_N_per_m.push_back(1e3);
        src.horizontal_force_N_per_m.push_back(1e5);
        src.horizontal_force_std_N_per_m.push_back(1e3);
      }
  src.pooled.assign(nV * nP, 0);
  for (std::size_t l = 0; l < nV; ++l)
    for (std::size_t m = 0; m < nP; ++m) {
      const double shallow = 100e3 + 100e3 * static_cast<double>(m) + 10e3 * static_cast<double>(l);
      src.knot_thrust_min_N_per_m.push_back(shallow);
      src.knot_thrust_max_N_per_m.push_back(2 * shallow);
    }
  t.scratch_source = src;
  return t;
}
}  // namespace

TEST(ScratchFloor, LookUpsBelowTheShallowestScratchAreCountedWithTheirWorkAndWarned) {
  const BitLayout b = ring_of_cutters(3, 20e-3, 13e-3, 40e-3);
  BitModel m(b, one_table(scratch_made_table()), {});
  // At 10 MPa the floor is the 4 m/s column's 150 + 40 = 190 kN/m.
  const double width = m.layout().cutters[0].swept_width();
  const OperatingPoint low{3 * width * 120e3, 60, 10e6};
  const BitState s = m.evaluate(low, m.as_loaded_forces(low.wob));
  EXPECT_NEAR(m.table(0).scratch_floor(), 190e3, 1e-6);
  EXPECT_EQ(s.counts.below_scratch_queries, s.counts.queries);
  EXPECT_NEAR(s.counts.below_scratch_work_fraction(), 1.0, 1e-12);
  Summary sm;
  const PointFigures fig{low.wob, low.rpm, low.bhp, s.rop, s.tob, s.mse_teale};
  notes_for_point(m, low, s, s.counts, fig, {}, sm);
  EXPECT_EQ(sm.json().at("table_below_shallowest_scratch_queries").get<std::size_t>(), s.counts.queries);
  bool warned = false;
  for (const auto& w : sm.json().at("warnings"))
    warned = warned || w.get<std::string>().find("below the shallowest scratch") != std::string::npos;
  EXPECT_TRUE(warned);
  // Between the floor and the ceiling (the 0.05 m/s column's 2 x 150 = 300 kN/m) nothing is counted.
  const OperatingPoint mid{3 * width * 250e3, 60, 10e6};
  const BitState h = m.evaluate(mid, m.as_loaded_forces(mid.wob));
  EXPECT_NEAR(m.table(0).scratch_ceiling(), 300e3, 1e-6);
  EXPECT_EQ(h.counts.below_scratch_queries, 0u);
  EXPECT_EQ(h.counts.above_scratch_queries, 0u);
  EXPECT_EQ(h.counts.below_scratch_work_fraction(), 0.0);
  // Above the ceiling: counted with all the work, and warned.
  const OperatingPoint high{3 * width * 400e3, 60, 10e6};
  const BitState u = m.evaluate(high, m.as_loaded_forces(high.wob));
  EXPECT_EQ(u.counts.above_scratch_queries, u.counts.queries);
  EXPECT_NEAR(u.counts.above_scratch_work_fraction(), 1.0, 1e-12);
  Summary su;
  const PointFigures fu{high.wob, high.rpm, high.bhp, u.rop, u.tob, u.mse_teale};
  notes_for_point(m, high, u, u.counts, fu, {}, su);
  bool said = false;
  for (const auto& w : su.json().at("warnings"))
    said = said || w.get<std::string>().find("above the deepest scratch") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(ScratchFloor, ATableOfCutsHasNoFloorAndNoKey) {
  const BitLayout b = ring_of_cutters(3, 20e-3, 13e-3, 40e-3);
  BitModel m(b, one_table(linear_table()), {});
  const OperatingPoint op{3000, 60, 10e6};
  const BitState s = m.evaluate(op, m.as_loaded_forces(op.wob));
  EXPECT_EQ(m.table(0).scratch_floor(), 0.0);
  EXPECT_EQ(s.counts.below_scratch_queries, 0u);
  Summary sm;
  const PointFigures fig{op.wob, op.rpm, op.bhp, s.rop, s.tob, s.mse_teale};
  notes_for_point(m, op, s, s.counts, fig, {}, sm);
  EXPECT_FALSE(sm.json().contains("table_below_shallowest_scratch_queries"));
}

TEST(ScratchFloor, TheOtherRuleBelowTheScratchesIsACornerOfTheFiguresInterval) {
  // decision 104: the rule is an assumption, so the figures are evaluated again under the other one.
  const BitLayout b = ring_of_cutters(3, 20e-3, 13e-3, 40e-3);
  SurrogateTable t = scratch_made_table();
  t.scratch_source->below_shallowest_rule = "origin";
  const double width = BitModel(b, one_table(t), {}).layout().cutters[0].swept_width();
  const OperatingPoint op{3 * width * 120e3, 60, 10e6};
  BitModel m(b, one_table(t), {});
  const PointReport central = analyse_operating_point(m, op, false);
  IntervalOptions io;
  io.interpolation = false;
  const PointIntervals iv = point_intervals(b, one_table(t), {}, central, false, io);
  EXPECT_EQ(iv.evaluations, 3u);  // the slow and fast corners, and the other rule
  const auto other = other_scratch_rule_tables(one_table(t));
  ASSERT_TRUE(other.has_value());
  EXPECT_EQ(other->front().table.scratch_source->below_shallowest_rule, "extend");
  BitModel mo(b, *other, {});
  const double rop_other = analyse_operating_point(mo, op, false).loaded.rop;
  EXPECT_NE(rop_other, central.loaded.rop);
  EXPECT_LE(iv.rop.low, rop_other);
  EXPECT_GE(iv.rop.high, rop_other);
  // A table of cuts has no such corner.
  EXPECT_FALSE(other_scratch_rule_tables(one_table(linear_table())).has_value());
}
