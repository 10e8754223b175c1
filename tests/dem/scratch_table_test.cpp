// A table made from scratches (decision 102, core/scratch_inversion.hpp and
// table_assembly.hpp): monotone regression of the thrust over depth, the origin, linear inversion,
// forces beyond the deepest scratch said, and the scratches kept in the table file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/surrogate_table.hpp"
#include "core/scratch_inversion.hpp"
#include "cutter_dem/sweep/sweep_runner.hpp"
#include "cutter_dem/sweep/table_assembly.hpp"
#include "cutter_dem/sweep/table_sweep.hpp"
#include "../test_dir.hpp"

using namespace drillsim;
using namespace drillsim::dem;
namespace fs = std::filesystem;

namespace {

ScratchPoint scratch(double d, double thrust, double fh, double se = 0.0) { return {d, thrust, se, fh, se}; }

}  // namespace

TEST(ScratchInversion, LinearScratchesGiveTheDuctileLawBackExactly) {
  // F = ζ ε d and F_h = ε d (Detournay & Defourny 1992) with ε 100 MPa, ζ 0.6: every force on the
  // knots' span inverts to d = F / (ζ ε), F_h = F / ζ, including below the shallowest scratch.
  std::vector<ScratchPoint> pts;
  for (double d : {1e-3, 2e-3, 4e-3}) pts.push_back(scratch(d, 0.6 * 100e6 * d, 100e6 * d));
  const ScratchKnots k = monotone_knots(pts);
  ASSERT_EQ(k.knots.size(), 3u);
  EXPECT_EQ(k.pooled, 0);
  for (double f : {1e4, 6e4, 1e5, 2.4e5}) {
    const InvertedPoint q = invert_at_force(k, f);
    ASSERT_TRUE(q.ok) << q.reason;
    EXPECT_NEAR(q.depth_m, f / 60e6, 1e-15);
    EXPECT_NEAR(q.horizontal_force_N_per_m, f / 0.6, 1e-6);
  }
}

TEST(ScratchInversion, AFallOfThrustWithDepthIsPooledSoTheDepthRisesWithForce) {
  // The 3 mm scratch needs less thrust than the 2 mm one (scatter): the two pool into one knot at
  // their mean depth and thrust, and d(F) rises through it.
  const ScratchKnots k =
      monotone_knots({scratch(1e-3, 100e3, 150e3), scratch(2e-3, 220e3, 300e3), scratch(3e-3, 200e3, 420e3),
                      scratch(6e-3, 400e3, 800e3)});
  ASSERT_EQ(k.knots.size(), 3u);
  EXPECT_EQ(k.pooled, 2);
  EXPECT_DOUBLE_EQ(k.knots[1].depth_m, 2.5e-3);
  EXPECT_DOUBLE_EQ(k.knots[1].thrust_N_per_m, 210e3);
  EXPECT_DOUBLE_EQ(k.knots[1].horizontal_force_N_per_m, 360e3);
  double last = 0;
  for (double f = 10e3; f <= 400e3; f += 10e3) {
    const InvertedPoint q = invert_at_force(k, f, BelowShallowest::origin);
    ASSERT_TRUE(q.ok) << f;
    EXPECT_GT(q.depth_m, last) << f;
    last = q.depth_m;
  }
}

TEST(ScratchInversion, AForceAboveTheDeepestScratchHoldsItsValuesAndSaysSoNotExtrapolated) {
  const ScratchKnots k = monotone_knots({scratch(1e-3, 100e3, 150e3), scratch(3e-3, 300e3, 400e3)});
  for (double f : {301e3, 1e6}) {
    const InvertedPoint q = invert_at_force(k, f);
    ASSERT_TRUE(q.ok);
    EXPECT_TRUE(q.above_deepest);
    EXPECT_DOUBLE_EQ(q.depth_m, 3e-3);  // held, not extrapolated
    EXPECT_DOUBLE_EQ(q.horizontal_force_N_per_m, 400e3);
  }
  EXPECT_FALSE(invert_at_force(k, 300e3).above_deepest);  // the deepest scratch itself
}

TEST(ScratchInversion, DepthErrorIsTheThrustErrorOverTheSlope) {
  // Knots 1 mm / 100 kN/m (se 5 kN/m) and 3 mm / 300 kN/m (se 15 kN/m): slope 1e8 N/m per m; at
  // F = 200 kN/m (halfway) the thrust's se is 10 kN/m, so the depth's is 0.1 mm.
  const ScratchKnots k = monotone_knots({{1e-3, 100e3, 5e3, 150e3, 2e3}, {3e-3, 300e3, 15e3, 400e3, 6e3}});
  const InvertedPoint q = invert_at_force(k, 200e3);
  ASSERT_TRUE(q.ok);
  EXPECT_NEAR(q.depth_m, 2e-3, 1e-15);
  EXPECT_NEAR(q.depth_stderr_m, 1e-4, 1e-15);
  EXPECT_NEAR(q.horizontal_force_N_per_m, 275e3, 1e-6);
  EXPECT_NEAR(q.horizontal_force_stderr_N_per_m, 4e3, 1e-9);
}

TEST(ScratchInversion, ScratchesWithoutPositiveThrustLeaveNoKnot) {
  const ScratchKnots k = monotone_knots({scratch(1e-3, -5e3, 10e3), scratch(2e-3, std::nan(""), 20e3)});
  EXPECT_TRUE(k.knots.empty());
  EXPECT_FALSE(invert_at_force(k, 1e3).ok);
}

namespace {

// A stand-in for the DEM's scratch: thrust = k(P) d (the ductile law, stiffer with pressure), F_h
// = thrust / 0.6, except at P = 30 MPa, where the deepest scratch needs less thrust than the one
// before it (to be pooled).
RunRecord fake_scratch(const SweepRun& r) {
  const double d = r.coords[0], P = r.coords[2];
  RunRecord rec;
  const double k = 60e6 * (1 + P / 30e6);  // N/m per m
  rec.mean_thrust_N_per_m = (P == 30e6 && d == 4e-3) ? k * 1.5e-3 : k * d;
  rec.mean_thrust_stderr_N_per_m = 1e3;
  rec.mean_horizontal_force_N_per_m = rec.mean_thrust_N_per_m / 0.6;
  rec.mean_horizontal_force_stderr_N_per_m = 2e3;
  rec.mean_cut_depth_m = d;
  return rec;
}

}  // namespace

TEST(ScratchTable, EachColumnIsInvertedAtTheForceAxisAndTheFileKeepsTheScratches) {
  SweepPlan plan;
  plan.axes = {{scratch_depth_axis, {1e-3, 2e-3, 4e-3}}, {table_axis::speed, {2.0}}, {table_axis::bhp, {10e6, 30e6}}};
  plan.base_seed = 3;
  const fs::path dir = drillsim::testing::process_path("drillsim_scratch_table");
  fs::remove_all(dir);
  const RunStore store(dir / "runs", "k", plan.run_count());
  run_sweep(plan, store, fake_scratch, {});
  const std::vector<double> forces{40e3, 100e3, 200e3, 300e3};
  const SurrogateTable t = assemble_scratch_table(plan, forces, BelowShallowest::origin, store, "scratch recipe");
  ASSERT_EQ(t.axes()[0].name, table_axis::force);
  ASSERT_EQ(t.axes().size(), 3u);
  // 10 MPa: k = 80 MN/m per m; deepest thrust 320 kN/m: every force inverts to F / k.
  for (std::size_t j = 0; j < forces.size(); ++j) {
    const std::size_t f = t.flat_index({j, 0, 0});
    ASSERT_FALSE(t.is_missing(f)) << t.case_info(f).failure_reason;
    EXPECT_NEAR(t.values(f).cut_depth_m, forces[j] / 80e6, 1e-12);
    EXPECT_NEAR(t.values(f).horizontal_force_N_per_m, forces[j] / 0.6, 1e-6);
  }
  // 30 MPa: k = 120 MN/m per m; the 2 and 4 mm scratches (240 and 180 kN/m) pool at 3 mm / 210 kN/m,
  // so 300 kN/m is beyond the sweep (the pool's values held, said in the note) and 200 kN/m lies on
  // the pool's segment.
  const std::size_t beyond = t.flat_index({3, 0, 1});
  ASSERT_FALSE(t.is_missing(beyond));
  EXPECT_DOUBLE_EQ(t.values(beyond).cut_depth_m, 3e-3);
  EXPECT_NE(t.case_info(beyond).note.find("the cutter would cut deeper"), std::string::npos) << t.case_info(beyond).note;
  const std::size_t on_pool = t.flat_index({2, 0, 1});
  ASSERT_FALSE(t.is_missing(on_pool));
  EXPECT_NEAR(t.values(on_pool).cut_depth_m, 1e-3 + (200e3 - 120e3) / (210e3 - 120e3) * 2e-3, 1e-12);
  // The file keeps the scratches and is read back with them.
  const fs::path file = dir / "t.h5";
  t.write(file);
  const SurrogateTable back = SurrogateTable::read(file);
  ASSERT_TRUE(back.scratch_source.has_value());
  EXPECT_EQ(back.scratch_source->depth_m, plan.axes[0].values);
  ASSERT_EQ(back.scratch_source->thrust_N_per_m.size(), 6u);
  EXPECT_DOUBLE_EQ(back.scratch_source->thrust_N_per_m[2 * 2 + 1], 120e6 * 1.5e-3);  // d = 4 mm, 30 MPa
  EXPECT_EQ(back.scratch_source->pooled[1], 2);
  EXPECT_EQ(back.scratch_source->pooled[0], 0);
  EXPECT_DOUBLE_EQ(back.scratch_source->knot_thrust_max_N_per_m[1], 210e3);  // the pool, 30 MPa
  EXPECT_DOUBLE_EQ(back.scratch_source->knot_thrust_min_N_per_m[0], 80e3);   // 1 mm at 10 MPa
  EXPECT_FALSE(back.is_missing(on_pool));
  // Below the shallowest scratch (10 MPa: 80 kN/m at 1 mm) a value is the origin's line, and says so.
  EXPECT_NE(back.case_info(t.flat_index({0, 0, 0})).note.find("not measured"), std::string::npos);
  EXPECT_TRUE(back.case_info(t.flat_index({1, 0, 0})).note.empty());  // 100 kN/m: between scratches
}

TEST(ScratchInversion, OnlyForcesBelowTheShallowestScratchAreMarkedAsTheOriginsLine) {
  const ScratchKnots k = monotone_knots({scratch(1e-3, 100e3, 150e3), scratch(3e-3, 300e3, 400e3)});
  EXPECT_TRUE(invert_at_force(k, 50e3).below_shallowest);
  EXPECT_TRUE(invert_at_force(k, 50e3, BelowShallowest::origin).below_shallowest);
  EXPECT_FALSE(invert_at_force(k, 100e3).below_shallowest);  // the scratch itself
  EXPECT_FALSE(invert_at_force(k, 200e3).below_shallowest);
}

TEST(ScratchInversion, BelowTheShallowestScratchTheTwoShallowestScratchesLineIsContinuedToItsZeroDepthThrust) {
  // Knots 1 mm / 200 kN/m (F_h 150) and 3 mm / 300 kN/m (F_h 400): 50 kN/m per mm, zero depth at
  // T* = 150 kN/m; below it the cutter rides with F_h in proportion to the thrust.
  const ScratchKnots k = monotone_knots({scratch(1e-3, 200e3, 150e3), scratch(3e-3, 300e3, 400e3)});
  const InvertedPoint on_line = invert_at_force(k, 175e3, BelowShallowest::extend);
  ASSERT_TRUE(on_line.ok);
  EXPECT_TRUE(on_line.below_shallowest);
  EXPECT_NEAR(on_line.depth_m, 0.5e-3, 1e-15);
  EXPECT_NEAR(on_line.horizontal_force_N_per_m, 87.5e3, 1e-6);
  const InvertedPoint at_zero = invert_at_force(k, 150e3, BelowShallowest::extend);
  EXPECT_NEAR(at_zero.depth_m, 0.0, 1e-15);
  EXPECT_NEAR(at_zero.horizontal_force_N_per_m, 25e3, 1e-6);
  const InvertedPoint riding = invert_at_force(k, 75e3, BelowShallowest::extend);
  EXPECT_EQ(riding.depth_m, 0.0);
  EXPECT_NEAR(riding.horizontal_force_N_per_m, 12.5e3, 1e-6);
  // The origin rule on the same knots: the sharp cutter's straight line.
  EXPECT_NEAR(invert_at_force(k, 100e3, BelowShallowest::origin).depth_m, 0.5e-3, 1e-15);
  // A line that would reach zero depth only at a negative thrust falls back to the origin's.
  const ScratchKnots steep = monotone_knots({scratch(1e-3, 100e3, 150e3), scratch(3e-3, 500e3, 400e3)});
  EXPECT_NEAR(invert_at_force(steep, 50e3, BelowShallowest::extend).depth_m, 0.5e-3, 1e-15);
}
