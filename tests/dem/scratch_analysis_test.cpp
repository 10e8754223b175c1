// The scratch sweep's analysis (cutter_dem/scratch/scratch_analysis.hpp) on synthetic sweeps:
// a ductile plateau ε = const then a brittle branch ε ∝ d^(−1/2) (Detournay & Defourny 1992;
// Richard et al. 2012) gives the plateau value, the −1/2 exponent and a transition depth within one
// grid step of where ε has dropped by the tolerance; a flat sweep has no transition; noise within
// the errors does not make one.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/grid_config.hpp"
#include "cutter_dem/scratch/scratch_analysis.hpp"

using drillsim::dem::scratch::analyse_scratch;
using drillsim::dem::scratch::ScratchPoint;

namespace {

constexpr double kUcs = 100e6;  // Pa

/// ε = UCS up to d*, UCS (d/d*)^(−1/2) past it; standard errors 5 MPa; ζ 0.5.
std::vector<ScratchPoint> ductile_then_brittle(const std::vector<double>& d, double d_star) {
  std::vector<ScratchPoint> p;
  for (double x : d) {
    const double e = x <= d_star ? kUcs : kUcs * std::sqrt(d_star / x);
    p.push_back({x, e, 5e6, 0.5});
  }
  return p;
}

}  // namespace

TEST(ScratchAnalysis, PlateauThenInverseSquareRootGivesThePlateauAndTheTransition) {
  const std::vector<double> d = drillsim::make_grid(0.1e-3, 10e-3, 9, true);  // steps of 10^(1/4)
  const double step = std::pow(10.0, 0.25);
  // d* between grid points (0.32-0.56 mm and 0.56-1 mm): the first brittle point is within the
  // tolerance of the plateau and joins it (so the plateau reads a few % low).
  for (double d_star : {0.5e-3, 0.6e-3}) {
    const auto a = analyse_scratch(ductile_then_brittle(d, d_star), 0.25);
    EXPECT_NEAR(a.ductile_specific_energy_Pa, kUcs, 0.05 * kUcs) << d_star;
    EXPECT_NEAR(a.ductile_drag_ratio, 0.5, 1e-12) << d_star;
    EXPECT_EQ(a.plateau_first, 0u);
    ASSERT_TRUE(std::isfinite(a.transition_depth_m)) << a.notes;
    // ε has dropped by 25% at (1 − 0.25)^(−2) d* on the exact curve: found within one grid step.
    const double expected = d_star / (0.75 * 0.75);
    EXPECT_LT(std::fabs(std::log(a.transition_depth_m / expected)), std::log(step) + 1e-12)
        << a.transition_depth_m << " vs " << expected;
    EXPECT_GT(a.transition_depth_m, d_star);
    EXPECT_NEAR(a.brittle_exponent, -0.5, 1e-9);
  }
}

TEST(ScratchAnalysis, FlatSweepHasNoTransition) {
  const std::vector<double> d = drillsim::make_grid(0.1e-3, 10e-3, 9, true);
  const auto a = analyse_scratch(ductile_then_brittle(d, 1.0), 0.25);  // d* past the sweep
  EXPECT_NEAR(a.ductile_specific_energy_Pa, kUcs, 1e-6 * kUcs);
  EXPECT_EQ(a.plateau_count, d.size());
  EXPECT_TRUE(std::isnan(a.transition_depth_m));
  EXPECT_TRUE(std::isnan(a.brittle_exponent));
  EXPECT_NE(a.notes.find("no transition"), std::string::npos) << a.notes;
}

TEST(ScratchAnalysis, NoiseWithinTheErrorsMakesNoTransition) {
  // ±20% scatter with 12% standard errors (two combined errors: 34%), and one deep dip that comes
  // back up: all on the plateau, no transition.
  const std::vector<double> d = drillsim::make_grid(0.1e-3, 10e-3, 9, true);
  const double scatter[] = {0.0, 0.2, -0.2, 0.1, -0.15, 0.2, -0.2, 0.05, -0.1};
  std::vector<ScratchPoint> p;
  for (std::size_t i = 0; i < d.size(); ++i) p.push_back({d[i], kUcs * (1 + scatter[i]), 0.12 * kUcs, 0.5});
  const auto a = analyse_scratch(p, 0.25);
  EXPECT_EQ(a.plateau_count, d.size());
  EXPECT_NEAR(a.ductile_specific_energy_Pa, kUcs, 0.05 * kUcs);
  EXPECT_TRUE(std::isnan(a.transition_depth_m)) << a.transition_depth_m;
  // With tight errors the same dip below 0.75 that recovers is still no transition: ε must keep falling.
  std::vector<ScratchPoint> q = ductile_then_brittle(d, 1.0);
  for (auto& x : q) x.specific_energy_stderr_Pa = 0.01 * kUcs;
  q[5].specific_energy_Pa = 0.6 * kUcs;
  const auto b = analyse_scratch(q, 0.25);
  EXPECT_TRUE(std::isnan(b.transition_depth_m)) << b.transition_depth_m;
}

TEST(ScratchAnalysis, FailedCasesAreSkipped) {
  const std::vector<double> d = drillsim::make_grid(0.1e-3, 10e-3, 9, true);
  auto p = ductile_then_brittle(d, 0.5e-3);
  p[0].specific_energy_Pa = std::nan("");  // the shallowest failed
  p[6].specific_energy_Pa = std::nan("");  // one brittle point failed
  const auto a = analyse_scratch(p, 0.25);
  EXPECT_EQ(a.plateau_first, 1u);
  EXPECT_NEAR(a.ductile_specific_energy_Pa, kUcs, 0.05 * kUcs);
  EXPECT_TRUE(std::isfinite(a.transition_depth_m));
  EXPECT_NEAR(a.brittle_exponent, -0.5, 1e-9);
}

TEST(ScratchAnalysis, BadInputIsRefused) {
  EXPECT_THROW(analyse_scratch({{2e-3, 1e8, 1e7, 0.5}, {1e-3, 1e8, 1e7, 0.5}}), std::invalid_argument);
  EXPECT_THROW(analyse_scratch({{1e-3, std::nan(""), 0, 0}}), std::invalid_argument);
  EXPECT_THROW(analyse_scratch({{1e-3, 1e8, 1e7, 0.5}}, 1.5), std::invalid_argument);
}
