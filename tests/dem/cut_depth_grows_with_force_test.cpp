// The cut depth is the output of the force: a larger vertical force cuts deeper; once the depth is
// established the rock resists the cut (mean horizontal force positive).
//
// Over three specimens (seeds), and with the low force away from the cutting threshold: at 0.15 MN/m
// the 6 mm cutter either rides the grains or digs in (~3 mm) depending on the realisation, and
// which one a given seed shows changes with round-off or the specimen (seed 1 of today's genesis
// rides at -0.67 mm: the cutter is carried on a grain under its flank, F_h/F_v = -tan 20°). At
// 0.25 MN/m every seed cuts: 4.6, 4.2, 2.5 mm against 9.0, 11.5, 5.2 mm at 0.8 MN/m (seeds 1-3).
#include <gtest/gtest.h>

#include "cut_test_util.hpp"

namespace drillsim::dem::cutting {

TEST(CutDepth, GrowsWithTheVerticalForce) {
  double low_mean = 0, high_mean = 0, low_final = 0, high_final = 0;
  const int seeds = 3;
  for (int seed = 1; seed <= seeds; ++seed) {
    CutSetup low_setup = test_cuts::small_cut(0.25e6), high_setup = test_cuts::small_cut(0.8e6);
    low_setup.material.seed = high_setup.material.seed = static_cast<std::uint64_t>(seed);
    const CutResult low = run_cut(low_setup);
    const CutResult high = run_cut(high_setup);
    std::printf("seed %d low: C=%.3g mm Fh=%.3g; high: C=%.3g mm Fh=%.3g; residual %.3g %.3g\n", seed,
                1e3 * low.figures.mean_cut_depth_m, low.figures.mean_horizontal_force_N_per_m,
                1e3 * high.figures.mean_cut_depth_m, high.figures.mean_horizontal_force_N_per_m,
                low.figures.energy_residual_fraction, high.figures.energy_residual_fraction);
    EXPECT_GT(low.figures.mean_cut_depth_m, 0.0) << "seed " << seed;
    EXPECT_GT(low.figures.mean_horizontal_force_N_per_m, 0.0) << "seed " << seed;
    EXPECT_GT(high.figures.mean_horizontal_force_N_per_m, 0.0) << "seed " << seed;
    low_mean += low.figures.mean_cut_depth_m / seeds;
    high_mean += high.figures.mean_cut_depth_m / seeds;
    low_final += low.figures.final_cut_depth_m / seeds;
    high_final += high.figures.final_cut_depth_m / seeds;
  }
  EXPECT_GT(high_mean, 1.5 * low_mean);
  EXPECT_GT(high_final, low_final);
}

}  // namespace drillsim::dem::cutting
