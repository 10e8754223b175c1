// A scratch whose depth varies in time (loading.depth as a profile; the drill scene's DEM check of a
// scratch table holds each cutter to the table's depth along the drill run): the tip follows
// y(t) = surface − d(t) — the held cutter's vertical speed is set each step to close the gap — ε is
// quoted at the profile's time mean, the vertical motion's work is booked, and a profile that leaves
// the rock or comes within 4 grains of the specimen's bottom is refused at loading.depth. The small
// test cut of cut_test_util.hpp (30 mm deep specimen, grains up to 1.66 mm).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "cut_test_util.hpp"

namespace drillsim::dem::cutting {
namespace {

CutSetup scratch_with_depth(TimeProfile d) {
  CutSetup s = test_cuts::small_cut(1.0);
  s.control = CutControl::Depth;
  s.depth_profile = std::move(d);
  s.depth_of_cut = s.depth_profile(0.0);
  return s;
}

TEST(CutScratchDepthProfile, TheTipFollowsTheDepthBelowTheSurface) {
  // 2 mm ± 0.5 mm at 400 Hz: four periods over the 10 ms cut.
  const CutSetup s = scratch_with_depth(TimeProfile::sines(2e-3, {SineTerm{0.25, 400.0, 0.0}}));
  ASSERT_TRUE(s.depth_varies());
  const CutResult r = run_cut(s);
  const auto& t = r.series.time_s;
  const auto& y = r.series.tip_y_m;
  ASSERT_GT(t.size(), 100u);
  // The tip's height relative to where it started is −(d(t) − d(0)), to a small fraction of the
  // 1 mm swing (the gap is closed every step; samples fall between steps).
  double worst = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    worst = std::max(worst, std::fabs((y[k] - y.front()) + (s.depth_profile(t[k]) - s.depth_profile(0.0))));
  EXPECT_LT(worst, 0.01 * 1e-3) << "largest gap between the tip and the profile, m";
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  EXPECT_NEAR(*hi - *lo, 1e-3, 0.02e-3);  // the whole swing, 2 × 0.5 mm
  // ε at the profile's mean depth; the vertical motion does work on the rock (the held scratch does none).
  EXPECT_DOUBLE_EQ(r.figures.specific_energy_Pa, r.figures.mean_horizontal_force_N_per_m / 2e-3);
  EXPECT_NE(r.series.work_vertical_J_per_m.back(), 0.0);
}

TEST(CutScratchDepthProfile, AProfileThatLeavesTheRockOrNearsTheBottomIsRefusedAtLoadingDepth) {
  // 2 mm × (1 ± 1.2) goes above the surface; 13 mm × (1 ± 0.9) reaches 24.7 mm, past 30 − 4 × 1.66 mm.
  for (const auto& [mean, amplitude] : {std::pair{2e-3, 1.2}, std::pair{13e-3, 0.9}}) {
    CutSetup s = scratch_with_depth(TimeProfile::sines(mean, {SineTerm{amplitude, 400.0, 0.0}}));
    try {
      s.validate();
      ADD_FAILURE() << "mean " << mean << ", amplitude " << amplitude << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("loading.depth"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(scratch_with_depth(TimeProfile::sines(2e-3, {SineTerm{0.5, 400.0, 0.0}})).validate());
}

}  // namespace
}  // namespace drillsim::dem::cutting
