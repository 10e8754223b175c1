// The surrogate table: interpolation exact at grid points and linear between them, edges and
// corners, range errors and counted clamps, one-point axes, the monotone scheme's shape
// preservation, failed cases refused or flagged, the file round trip, and the consistency checks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/grid_config.hpp"
#include "core/hash.hpp"
#include "core/hdf5_io.hpp"
#include "core/surrogate_table.hpp"
#include "core/synthetic_table.hpp"
#include "core/table_consistency.hpp"
#include "core/table_interpolation.hpp"
#include "../test_dir.hpp"

using namespace drillsim;
namespace fs = std::filesystem;

namespace {
// A table whose values are an arbitrary non-linear function, so "linear between grid points" is a
// property of the interpolant and not of the data.
double f_depth(double F, double V, double P) { return 1e-15 * F * F + 0.3e-3 * std::sqrt(V) + 1e-3 / (1.0 + P * 1e-7); }
double f_horiz(double F, double V, double P) { return 0.5 * F + 1e3 * V * V - 1e-4 * P; }

SurrogateTable nonlinear_table() {
  SurrogateTable t({{table_axis::force, {1e5, 3e5, 6e5, 1e6}},
                    {table_axis::speed, {0.5, 1.0, 2.0}},
                    {table_axis::bhp, {0.0, 10e6, 30e6}}});
  for (std::size_t i = 0; i < t.case_count(); ++i) {
    const auto g = t.grid_index(i);
    const double F = t.axes()[0].values[g[0]], V = t.axes()[1].values[g[1]], P = t.axes()[2].values[g[2]];
    t.set_case(i, {f_depth(F, V, P), 1e-5, f_horiz(F, V, P), 10.0}, {});
  }
  return t;
}

fs::path temp_file(const std::string& name) {
  const fs::path dir = drillsim::testing::process_path("drillsim_table_test");
  fs::create_directories(dir);
  return dir / name;
}
}  // namespace

TEST(SurrogateTableInterpolation, ExactAtEveryGridPointForBothSchemes) {
  const SurrogateTable t = nonlinear_table();
  for (auto scheme : {InterpolationScheme::multilinear, InterpolationScheme::monotone_cubic}) {
    TableInterpolator in(t, {scheme});
    for (std::size_t i = 0; i < t.case_count(); ++i) {
      const auto g = t.grid_index(i);
      const double q[3] = {t.axes()[0].values[g[0]], t.axes()[1].values[g[1]], t.axes()[2].values[g[2]]};
      const CaseValues v = in.at(q);
      EXPECT_DOUBLE_EQ(v.cut_depth_m, t.cut_depth()[i]) << i;
      EXPECT_DOUBLE_EQ(v.horizontal_force_N_per_m, t.horizontal_force()[i]) << i;
    }
  }
}

TEST(SurrogateTableInterpolation, MultilinearIsLinearBetweenGridPointsAlongEachAxis) {
  const SurrogateTable t = nonlinear_table();
  TableInterpolator in(t);
  // Along force between nodes 1 and 2 at a grid (V, P): the straight line through the two nodes.
  for (double s : {0.1, 0.37, 0.5, 0.9}) {
    const double F = 3e5 + s * 3e5;
    const double q[3] = {F, 1.0, 10e6};
    const double expect = (1 - s) * f_depth(3e5, 1.0, 10e6) + s * f_depth(6e5, 1.0, 10e6);
    EXPECT_NEAR(in.at(q).cut_depth_m, expect, 1e-15);
  }
  // Inside a cell: the trilinear blend of its eight corners.
  const double sF = 0.25, sV = 0.6, sP = 0.3;
  const double q[3] = {1e5 + sF * 2e5, 0.5 + sV * 0.5, sP * 10e6};
  double expect = 0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        const double w = (a ? sF : 1 - sF) * (b ? sV : 1 - sV) * (c ? sP : 1 - sP);
        expect += w * f_horiz(a ? 3e5 : 1e5, b ? 1.0 : 0.5, c ? 10e6 : 0.0);
      }
  EXPECT_NEAR(in.at(q).horizontal_force_N_per_m, expect, 1e-9 * std::abs(expect));
}

TEST(SurrogateTableInterpolation, EdgesAndCornersAreInRangeAndExact) {
  const SurrogateTable t = nonlinear_table();
  for (auto scheme : {InterpolationScheme::multilinear, InterpolationScheme::monotone_cubic}) {
    TableInterpolator in(t, {scheme});
    const double corner_hi[3] = {1e6, 2.0, 30e6};
    EXPECT_DOUBLE_EQ(in.at(corner_hi).cut_depth_m, f_depth(1e6, 2.0, 30e6));
    const double corner_lo[3] = {1e5, 0.5, 0.0};
    EXPECT_DOUBLE_EQ(in.at(corner_lo).cut_depth_m, f_depth(1e5, 0.5, 0.0));
    // On the top face of the force axis, between speed nodes: linear along speed for multilinear.
    const double edge[3] = {1e6, 0.75, 30e6};
    const double v = in.at(edge).cut_depth_m;
    const double lo = f_depth(1e6, 0.5, 30e6), hi = f_depth(1e6, 1.0, 30e6);
    if (scheme == InterpolationScheme::multilinear) {
      EXPECT_NEAR(v, 0.5 * (lo + hi), 1e-15);
    } else {
      EXPECT_GE(v, std::min(lo, hi));
      EXPECT_LE(v, std::max(lo, hi));
    }
    EXPECT_EQ(in.counters().clamped_queries, 0u);
  }
}

TEST(SurrogateTableInterpolation, OutOfRangeIsAnErrorNamingTheAxisAndValue) {
  const SurrogateTable t = nonlinear_table();
  TableInterpolator in(t);
  const double q[3] = {2e6, 1.0, 0.0};
  try {
    in.at(q);
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("force_N_per_m=2e+06"), std::string::npos) << m;
    EXPECT_NE(m.find("[100000, 1e+06]"), std::string::npos) << m;
  }
  const double q2[3] = {5e5, 1.0, -1.0};
  EXPECT_THROW(in.at(q2), SimulationError);
}

TEST(SurrogateTableInterpolation, ClampedQueriesUseTheEdgeAndAreCountedPerAxis) {
  const SurrogateTable t = nonlinear_table();
  TableInterpolator in(t, {InterpolationScheme::multilinear, true});
  const double above[3] = {5e6, 1.0, 0.0};
  const double edge[3] = {1e6, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(in.at(above).cut_depth_m, in.at(edge).cut_depth_m);
  const double corner[3] = {1e4, 0.1, 50e6};  // below force and speed, above BHP
  EXPECT_DOUBLE_EQ(in.at(corner).cut_depth_m, f_depth(1e5, 0.5, 30e6));
  EXPECT_EQ(in.counters().queries, 3u);
  EXPECT_EQ(in.counters().clamped_queries, 2u);
  EXPECT_EQ(in.counters().clamped_by_axis.at(table_axis::force), 2u);
  EXPECT_EQ(in.counters().clamped_by_axis.at(table_axis::speed), 1u);
  EXPECT_EQ(in.counters().clamped_by_axis.at(table_axis::bhp), 1u);
}

TEST(SurrogateTableInterpolation, OnePointAxisIsConstantAndInRangeOnlyAtItsPoint) {
  SurrogateTable t({{table_axis::force, {1e5, 1e6}}, {table_axis::speed, {1.0}}, {table_axis::bhp, {0.0}}});
  t.set_case(0, {1e-3, 0, 100, 0}, {});
  t.set_case(1, {5e-3, 0, 500, 0}, {});
  TableInterpolator in(t);
  EXPECT_NEAR(in.at({{table_axis::force, 5.5e5}}).cut_depth_m, 3e-3, 1e-15);  // axes left out have one point
  const double at_point[3] = {5.5e5, 1.0, 0.0};
  EXPECT_NEAR(in.at(at_point).horizontal_force_N_per_m, 300.0, 1e-9);
  const double off[3] = {5.5e5, 2.0, 0.0};
  EXPECT_THROW(in.at(off), SimulationError);
  TableInterpolator clamped(t, {InterpolationScheme::monotone_cubic, true});
  EXPECT_NEAR(clamped.at(off).cut_depth_m, 3e-3, 1e-15);
  EXPECT_EQ(clamped.counters().clamped_by_axis.at(table_axis::speed), 1u);
}

TEST(SurrogateTableInterpolation, NamedQueryMustGiveEveryAxisWithSeveralPoints) {
  const SurrogateTable t = nonlinear_table();
  TableInterpolator in(t);
  EXPECT_THROW(in.at({{table_axis::force, 2e5}, {table_axis::speed, 1.0}}), InputError);  // bhp missing
  EXPECT_THROW(in.at({{table_axis::force, 2e5}, {table_axis::speed, 1.0}, {table_axis::bhp, 0.0}, {"amplitude_N_per_m", 1.0}}),
               InputError);
  EXPECT_NO_THROW(in.at({{table_axis::force, 2e5}, {table_axis::speed, 1.0}, {table_axis::bhp, 0.0}}));
}

TEST(SurrogateTableInterpolation, MonotoneCubicPreservesMonotonicityAndDoesNotOvershoot) {
  // Separable, strongly curved data, increasing in F and V, decreasing in P, with a flat stretch
  // and a step in F: a plain cubic would overshoot both.
  const std::vector<double> F = {0, 1e5, 2e5, 2.1e5, 5e5, 1e6}, V = {0.1, 0.2, 1, 3}, P = {0, 5e6, 40e6};
  auto gF = [](double f) { return f < 1.5e5 ? 1.0 : (f < 4e5 ? 1.0 + 9.0 * (f - 1.5e5) / 6e4 : 40.0 + f * 1e-5); };
  auto gV = [](double v) { return 1.0 + std::log(v / 0.05); };
  auto gP = [](double p) { return 1.0 / (1.0 + p / 5e6); };
  SurrogateTable t({{table_axis::force, F}, {table_axis::speed, V}, {table_axis::bhp, P}});
  for (std::size_t i = 0; i < t.case_count(); ++i) {
    const auto g = t.grid_index(i);
    const double d = 1e-4 * gF(F[g[0]]) * gV(V[g[1]]) * gP(P[g[2]]);
    t.set_case(i, {d, 0, d, 0}, {});
  }
  TableInterpolator in(t, {InterpolationScheme::monotone_cubic});
  auto depth = [&](double f, double v, double p) {
    const double q[3] = {f, v, p};
    return in.at(q).cut_depth_m;
  };
  const int n = 400;
  for (double v : {0.1, 0.15, 0.7, 2.5}) {
    for (double p : {0.0, 3e6, 20e6}) {
      double prev = -1;
      for (int i = 0; i <= n; ++i) {
        const double d = depth(1e6 * i / n, v, p);
        EXPECT_GE(d, prev - 1e-18) << "force " << 1e6 * i / n;
        prev = d;
      }
    }
  }
  for (double f : {5e4, 2.05e5, 7e5}) {
    double prev_v = -1, prev_p = 1e9;
    for (int i = 0; i <= n; ++i) {
      const double dv = depth(f, 0.1 + 2.9 * i / n, 1e6);
      const double dp = depth(f, 0.5, 40e6 * i / n);
      EXPECT_GE(dv, prev_v - 1e-18);
      EXPECT_LE(dp, prev_p + 1e-18);
      prev_v = dv;
      prev_p = dp;
    }
  }
  // It is C¹ (unlike multilinear): slopes left and right of an interior speed node agree.
  auto slope_jump = [&](TableInterpolator& ti) {
    const double h = 1e-6;
    auto d = [&](double v) {
      const double q[3] = {7e5, v, 1e6};
      return ti.at(q).cut_depth_m;
    };
    const double left = (d(1.0) - d(1.0 - h)) / h, right = (d(1.0 + h) - d(1.0)) / h;
    return std::abs(left - right) / std::abs(left + right);
  };
  TableInterpolator linear(t);
  EXPECT_LT(slope_jump(in), 1e-4);
  EXPECT_GT(slope_jump(linear), 0.1);
  // The flat stretch in F (values equal at 0 and 1e5) stays flat: no dip or bump.
  EXPECT_NEAR(depth(0.5e5, 1.0, 0.0), depth(0.0, 1.0, 0.0), 1e-18);
}

TEST(SurrogateTableInterpolation, MonotoneCubicReproducesALinearFunctionExactly) {
  SurrogateTable t({{table_axis::force, {0, 1, 3, 7}}, {table_axis::speed, {1, 2, 5}}});
  for (std::size_t i = 0; i < t.case_count(); ++i) {
    const auto g = t.grid_index(i);
    const double d = 2.0 * t.axes()[0].values[g[0]] + 0.5 * t.axes()[1].values[g[1]];
    t.set_case(i, {d, 0, d, 0}, {});
  }
  TableInterpolator in(t, {InterpolationScheme::monotone_cubic});
  const double q[2] = {4.2, 3.3};
  EXPECT_NEAR(in.at(q).cut_depth_m, 2.0 * 4.2 + 0.5 * 3.3, 1e-12);
}

TEST(SurrogateTableMissingCases, QueriesTouchingAFailedCaseAreRefusedNamingTheCase) {
  SurrogateTable t = nonlinear_table();
  const std::size_t bad = t.flat_index({2, 1, 0});  // F = 6e5, V = 1, P = 0
  t.set_failed(bad, {CaseStatus::failed, {7}, 1.0, 0, 0, "cutter bottomed out"});
  EXPECT_EQ(t.cases_failed(), 1u);
  TableInterpolator in(t);
  const double touching[3] = {5e5, 1.5, 0.0};
  try {
    in.at(touching);
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cutter bottomed out"), std::string::npos) << m;
    EXPECT_NE(m.find("force_N_per_m=600000"), std::string::npos) << m;
  }
  const double far[3] = {2e5, 0.7, 20e6};  // a cell that does not include the failed point
  EXPECT_NO_THROW(in.at(far));
  // On the grid line F = 3e5 exactly, the failed neighbour has zero weight and is not touched.
  const double beside[3] = {3e5, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(in.at(beside).cut_depth_m, f_depth(3e5, 1.0, 0.0));
  // The cubic stencil is wider: the next cell along force touches the failed point too.
  TableInterpolator cubic(t, {InterpolationScheme::monotone_cubic});
  const double next_cell[3] = {2e5, 1.0, 0.0};
  EXPECT_THROW(cubic.at(next_cell), SimulationError);
}

TEST(SurrogateTableMissingCases, FlagPolicyRenormalisesOverPresentNeighboursAndCounts) {
  SurrogateTable t({{table_axis::force, {0.0, 1.0}}, {table_axis::speed, {0.0, 1.0}}});
  t.set_case(0, {1.0, 0, 1.0, 0}, {});
  t.set_case(1, {2.0, 0, 2.0, 0}, {});
  t.set_case(2, {3.0, 0, 3.0, 0}, {});
  t.set_failed(3, {CaseStatus::failed, {}, 0, 0, 0, "diverged"});
  TableInterpolator in(t, {InterpolationScheme::multilinear, false, MissingCasePolicy::flag});
  const double q[2] = {0.5, 0.5};  // weights 1/4 each; the failed corner's quarter is dropped
  EXPECT_NEAR(in.at(q).cut_depth_m, (1.0 + 2.0 + 3.0) / 3.0, 1e-15);
  EXPECT_EQ(in.counters().flagged_queries, 1u);
}

TEST(SurrogateTableFile, RoundTripKeepsAxesFieldsCasesAndProvenance) {
  SurrogateTable t = nonlinear_table();
  t.set_failed(5, {CaseStatus::failed, {11, 12}, 3.5, 40, 7, "diverged at step 1200"});
  TableCase c{CaseStatus::done, {1, 2, 3}, 12.25, 130, 45, ""};
  t.set_case(0, {1e-3, 2e-5, 4e5, 1e3}, c);
  t.recipe = "material: carthage\ncutter: {back_rake: 20 deg}\n";
  const fs::path file = temp_file("round_trip.h5");
  t.write(file);
  const SurrogateTable r = SurrogateTable::read(file);
  ASSERT_EQ(r.axis_count(), 3u);
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_EQ(r.axes()[a].name, t.axes()[a].name);
    EXPECT_EQ(r.axes()[a].values, t.axes()[a].values);
  }
  for (std::size_t i = 0; i < t.case_count(); ++i) {
    if (i == 5) continue;
    EXPECT_EQ(r.cut_depth()[i], t.cut_depth()[i]);
    EXPECT_EQ(r.cut_depth_std()[i], t.cut_depth_std()[i]);
    EXPECT_EQ(r.horizontal_force()[i], t.horizontal_force()[i]);
    EXPECT_EQ(r.horizontal_force_std()[i], t.horizontal_force_std()[i]);
  }
  EXPECT_TRUE(std::isnan(r.cut_depth()[5]));
  EXPECT_EQ(r.case_info(5).status, CaseStatus::failed);
  EXPECT_EQ(r.case_info(5).failure_reason, "diverged at step 1200");
  EXPECT_EQ(r.case_info(5).seeds, (std::vector<std::uint64_t>{11, 12}));
  EXPECT_EQ(r.case_info(0).seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(r.case_info(0).wall_seconds, 12.25);
  EXPECT_EQ(r.case_info(0).tensile_cracks, 130);
  EXPECT_EQ(r.case_info(0).shear_cracks, 45);
  EXPECT_EQ(r.recipe, t.recipe);
  EXPECT_EQ(r.recipe_hash, recipe_hash(t.recipe));
  EXPECT_FALSE(r.created_at.empty());
  EXPECT_EQ(r.cases_failed(), 1u);
  // The design's datasets and attributes are where the design puts them.
  const h5::Reader raw(file);
  for (const char* p : {"/axes/force_N_per_m", "/axes/speed_m_per_s", "/axes/bhp_Pa", "/mean_cut_depth_m",
                        "/mean_cut_depth_std_m", "/mean_horizontal_force_N_per_m", "/mean_horizontal_force_std_N_per_m",
                        "/cases/status"}) {
    EXPECT_TRUE(raw.exists(p)) << p;
  }
  std::vector<std::size_t> shape;
  raw.read("/mean_cut_depth_m", &shape);
  EXPECT_EQ(shape, (std::vector<std::size_t>{4, 3, 3}));
  EXPECT_EQ(raw.attribute_string("/", "kind"), "surrogate_table");
  for (const char* a : {"recipe", "recipe_hash", "drillsim_version", "created_at", "cases_failed"}) {
    EXPECT_TRUE(raw.has_attribute("/", a)) << a;
  }
  fs::remove(file);
}

TEST(SurrogateTableFile, TheCodeThatMadeItAndTheCodeThatReproducedItAreKeptAndRecognised) {
  // decision 113: a build whose DEM code re-ran cases of the table with the same bits (bench/tables/
  // check_reproduction.py) is listed, and a reuse under it is not told the code differs.
  SurrogateTable t = nonlinear_table();
  t.code_version = "aaaa000000000001";
  t.reproduced_by = {"bbbb000000000002", "cccc000000000003"};
  const fs::path file = temp_file("reproduced.h5");
  t.write(file);
  const SurrogateTable r = SurrogateTable::read(file);
  EXPECT_EQ(r.code_version, "aaaa000000000001");
  EXPECT_EQ(r.reproduced_by, t.reproduced_by);
  EXPECT_EQ(h5::Reader(file).attribute_string("/", "reproduced_by_code_versions"),
            "bbbb000000000002, cccc000000000003");
  for (const char* v : {"aaaa000000000001", "bbbb000000000002", "cccc000000000003"}) EXPECT_TRUE(r.made_or_reproduced_by(v)) << v;
  EXPECT_FALSE(r.made_or_reproduced_by("dddd000000000004"));
  EXPECT_FALSE(r.made_or_reproduced_by(""));
  // A table without the list reads an empty one, and only its maker is recognised.
  SurrogateTable plain = nonlinear_table();
  plain.code_version = "aaaa000000000001";
  plain.write(file);
  const SurrogateTable p = SurrogateTable::read(file);
  EXPECT_TRUE(p.reproduced_by.empty());
  EXPECT_FALSE(h5::Reader(file).has_attribute("/", "reproduced_by_code_versions"));
  EXPECT_FALSE(p.made_or_reproduced_by("bbbb000000000002"));
  fs::remove(file);
}

TEST(SurrogateTableFile, ExtraAxesSurviveTheRoundTripAndCanBePinned) {
  SyntheticTableSpec s;
  s.axes = {{table_axis::force, {1e5, 1e6}}, {table_axis::speed, {1.0, 2.0}}, {table_axis::bhp, {0.0}},
            {"amplitude_N_per_m", {0.0, 1e5, 2e5}}};
  const SurrogateTable t = make_synthetic_table(s);
  const fs::path file = temp_file("extra_axes.h5");
  t.write(file);
  const SurrogateTable r = SurrogateTable::read(file);
  ASSERT_EQ(r.axis_count(), 4u);
  EXPECT_EQ(r.axes()[3].name, "amplitude_N_per_m");
  const SurrogateTable pinned = pin_axes(r, {{"amplitude_N_per_m", 5e4}});
  EXPECT_EQ(pinned.axis_count(), 3u);
  EXPECT_FALSE(pinned.has_axis("amplitude_N_per_m"));
  TableInterpolator in(pinned);
  EXPECT_NEAR(in.at({{table_axis::force, 5e5}, {table_axis::speed, 1.0}}).cut_depth_m, s.law.cut_depth(5e5, 1, 0), 1e-15);
  EXPECT_THROW(pin_axes(r, {{table_axis::force, 5e5}}), InputError);
  fs::remove(file);
}

TEST(SurrogateTableFile, ReadingRefusesFilesThatAreNotTables) {
  const fs::path file = temp_file("not_a_table.h5");
  {
    h5::Writer w(file);
    w.write("/x", {1.0, 2.0});
    w.commit();
  }
  EXPECT_THROW(SurrogateTable::read(file), InputError);
  fs::remove(file);
  EXPECT_THROW(SurrogateTable::read(temp_file("absent.h5")), InputError);
  EXPECT_THROW(SurrogateTable({{table_axis::force, {1.0, 1.0}}, {table_axis::speed, {1.0}}}), InputError);
  EXPECT_THROW(SurrogateTable({{table_axis::force, {1.0}}}), InputError);  // no speed axis
}

TEST(SurrogateTableConsistency, DepthFallingWithForceOrRisingWithBhpBeyondTheStandardErrorIsReported) {
  SyntheticTableSpec s;
  s.law.bhp_coefficient = 2.0;
  s.law.relative_spread = 0.01;
  s.axes = {{table_axis::force, {1e5, 2e5, 4e5}}, {table_axis::speed, {1.0}}, {table_axis::bhp, {0.0, 10e6, 20e6}}};
  SurrogateTable t = make_synthetic_table(s);
  EXPECT_TRUE(check_table_consistency(t).ok());
  EXPECT_EQ(check_table_consistency(t).pairs_checked, 2u * 3u + 3u * 2u);
  // A dip in depth at (F=2e5, P=10e6) larger than its standard error: one force violation below it
  // ... and one BHP violation above it (depth rises from P=10e6 to 20e6).
  const std::size_t i = t.flat_index({1, 0, 1});
  CaseValues v = t.values(i);
  const double below = t.values(t.flat_index({0, 0, 1})).cut_depth_m;
  v.cut_depth_m = 0.8 * below;
  t.set_case(i, v, {});
  const auto rep = check_table_consistency(t);
  ASSERT_EQ(rep.violations.size(), 2u);
  EXPECT_EQ(rep.violations[0].law, "cut depth falls as force rises");
  EXPECT_EQ(rep.violations[1].law, "cut depth rises as BHP rises");
  // A dip within the standard error is noise, not a violation.
  v.cut_depth_m = below * (1.0 - 0.001);
  v.cut_depth_std_m = 0.01 * below;
  t.set_case(i, v, {});
  for (const auto& viol : check_table_consistency(t).violations) EXPECT_NE(viol.law, "cut depth falls as force rises");
}

TEST(SyntheticTable, FollowsItsStatedLinearLawAndRecordsItInTheRecipe) {
  SyntheticTableSpec s;
  s.law.intrinsic_specific_energy_Pa = 120e6;
  s.law.force_ratio_zeta = 0.75;
  s.axes = {{table_axis::force, {0.0, 1e5, 1e6}}, {table_axis::speed, {0.5, 2.0}}};
  const SurrogateTable t = make_synthetic_table(s);
  TableInterpolator in(t);
  const CaseValues v = in.at({{table_axis::force, 4e5}, {table_axis::speed, 1.0}});
  EXPECT_NEAR(v.cut_depth_m, 4e5 / (0.75 * 120e6), 1e-15);               // d = F / (ζ ε)
  EXPECT_NEAR(v.horizontal_force_N_per_m, 4e5 / 0.75, 1e-6);              // h = ε d = F / ζ
  EXPECT_NE(t.recipe.find("zeta: 0.75"), std::string::npos) << t.recipe;
  EXPECT_NE(t.recipe.find("kind: synthetic"), std::string::npos);
}

TEST(GridConfig, ListsAndLinearOrLogRanges) {
  const Config c = Config::parse(
      "a: [1 kN, 2 kN, 5 kN]\nb: {from: 10 kN/m, to: 1000 kN/m, points: 3, spacing: log}\n"
      "c: {from: 0 rpm, to: 120 rpm, points: 5}\nd: [3, 2]\ne: {from: 2, to: 1, points: 3}\n",
      "g.yaml");
  EXPECT_EQ(read_grid(c, "a", Quantity::Force), (std::vector<double>{1e3, 2e3, 5e3}));
  const auto b = read_grid(c, "b", Quantity::ForcePerLength);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b[1], 1e5, 1e-6);
  const auto rpm = read_grid(c, "c", Quantity::AngularSpeed, {}, 2 * 3.141592653589793 / 60);
  EXPECT_NEAR(rpm[4], 120 * 2 * 3.141592653589793 / 60, 1e-12);
  EXPECT_THROW(read_grid(c, "d", Quantity::Dimensionless), InputError);
  EXPECT_NO_THROW(read_grid(c, "d", Quantity::Dimensionless, {}, 1.0, true));
  EXPECT_THROW(read_grid(c, "e", Quantity::Dimensionless), InputError);
}

TEST(SurrogateTableFile, ReadingRefusesDepthsAndForcesNoCutterCanHave) {
  // A table of 1e30 m depths drove a bit model to an ROP of 4e34 m/h (issue #16, item 7): values
  // outside the plausible range (surrogate_table.hpp) are refused at load, naming the case.
  SurrogateTable t = nonlinear_table();
  for (std::size_t i = 0; i < t.case_count(); ++i) t.set_case(i, {1e30, 0.0, 1e5, 10.0}, {});
  const fs::path file = temp_file("absurd_depths.h5");
  t.write(file);
  std::string msg;
  try {
    SurrogateTable::read(file);
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("absurd_depths.h5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("36 of its 36 grid points have a mean cut depth outside the plausible range"), std::string::npos)
      << msg;
  SurrogateTable f = nonlinear_table();
  f.set_case(3, {1e-3, 0.0, -5e12, 10.0}, {});
  f.write(file);
  EXPECT_THROW(SurrogateTable::read(file), InputError);
  SurrogateTable ok = nonlinear_table();
  ok.set_case(3, {-2e-3, 0.0, 1e3, 10.0}, {});  // a point where the cutter rode on the rock: allowed
  ok.write(file);
  EXPECT_NO_THROW(SurrogateTable::read(file));
  fs::remove(file);
}

TEST(SurrogateTableSpreadShift, MovesEveryDoneCaseByKSpreadsAndLeavesMissingCasesMissing) {
  SurrogateTable t({{table_axis::force, {1e5, 1e6, 2e6}}, {table_axis::speed, {1.0}}});
  t.set_case(0, {1e-3, 2e-4, 100, 10}, {});
  t.set_case(1, {5e-3, 1e-3, 500, 50}, {});
  t.set_failed(2, {});
  const SurrogateTable lo = shifted_by_spread(t, -1.0);
  const SurrogateTable hi = shifted_by_spread(t, 2.0);
  EXPECT_DOUBLE_EQ(lo.values(0).cut_depth_m, 0.8e-3);
  EXPECT_DOUBLE_EQ(lo.values(1).horizontal_force_N_per_m, 450.0);
  EXPECT_DOUBLE_EQ(hi.values(1).cut_depth_m, 7e-3);
  EXPECT_DOUBLE_EQ(hi.values(0).cut_depth_std_m, 2e-4);  // spreads kept
  EXPECT_TRUE(lo.is_missing(2));
  EXPECT_NE(lo.recipe_hash, t.recipe_hash);
  EXPECT_NE(lo.recipe_hash, hi.recipe_hash);
}
