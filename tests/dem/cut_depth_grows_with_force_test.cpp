// The cut depth is the output of the force: a larger vertical force cuts deeper; once the depth is
// established the rock resists the cut (mean horizontal force positive).
#include <gtest/gtest.h>

#include "cut_test_util.hpp"

namespace drillsim::dem::cutting {

TEST(CutDepth, GrowsWithTheVerticalForce) {
  const CutResult low = run_cut(test_cuts::small_cut(0.15e6));
  const CutResult high = run_cut(test_cuts::small_cut(0.4e6));
  std::printf("low: C=%.3g mm Fh=%.3g; high: C=%.3g mm Fh=%.3g; residual %.3g %.3g steps %ld pss %.3g\n",
              1e3 * low.figures.mean_cut_depth_m, low.figures.mean_horizontal_force_N_per_m,
              1e3 * high.figures.mean_cut_depth_m, high.figures.mean_horizontal_force_N_per_m,
              low.figures.energy_residual_fraction, high.figures.energy_residual_fraction, high.steps,
              high.particle_steps_per_second);
  EXPECT_GT(low.figures.mean_cut_depth_m, 0.0);
  EXPECT_GT(high.figures.mean_cut_depth_m, 1.3 * low.figures.mean_cut_depth_m);
  EXPECT_GT(high.figures.final_cut_depth_m, low.figures.final_cut_depth_m);
  EXPECT_GT(low.figures.mean_horizontal_force_N_per_m, 0.0);
  EXPECT_GT(high.figures.mean_horizontal_force_N_per_m, 0.0);
}

}  // namespace drillsim::dem::cutting
