// The depth's reference surface (cutter_dem/cutting/reference_surface.hpp): the tip height at which
// the cutter, lowered vertically, first touches the intact grains. A disk right under the tip is
// touched by the tip (at the disk's top); a disk under the flank by the flank, which rises behind the
// tip at the clearance angle θ: the tip stops at y_c + R / cos θ − u tan θ, u the disk's distance
// behind the tip. A cutter that rides on the intact surface under a small force reads a depth of
// about zero.
#include <gtest/gtest.h>

#include <cmath>

#include "cut_test_util.hpp"
#include "cutter_dem/cutting/reference_surface.hpp"

namespace drillsim::dem::cutting {

TEST(CutReferenceSurface, LoweredCutterTouchesADiskWithItsTipOrItsFlank) {
  CutterGeometry g;  // 20° back rake, 90° cutter angle: the flank rises behind the tip at 20°
  const double R = 1e-3, cy = 0.01, th = 0.5 * M_PI + g.back_rake - g.cutter_angle;  // the clearance
  EXPECT_NEAR(touching_tip_height(g, 0.05, 0.05, cy, R), cy + R, 1e-12);
  const double u = 4e-3;  // the disk 4 mm behind the tip: under the flank's interior
  EXPECT_NEAR(touching_tip_height(g, 0.05, 0.05 - u, cy, R), cy + R / std::cos(th) - u * std::tan(th), 1e-12);
  // Far from the outline horizontally: no vertical position touches it.
  EXPECT_TRUE(std::isinf(touching_tip_height(g, 0.05, 0.08, cy, R)));
}

TEST(CutReferenceSurface, CutterRidingOnTheIntactSurfaceReadsAboutZeroDepth) {
  // A small force (30 kN/m) does not break the surface: the cutter slides over the grain tops.
  // At 0.5 m/s (the shipped table's lowest speed), over three specimens. At 2 m/s a grain standing
  // half a grain proud ahead of the tip can launch the 2.5 kg/m cutter: its raked face wedges the
  // grain, whose bonds break, up at ~6 m/s and the cutter at ~10 m/s, which then flies ~4 mm
  // (v²m/2F; measured on seed 1, docs/cutting.md "The cutter's hop") — a flight, not a reading of
  // the surface. The hop grows as V², so at 0.5 m/s the cutter follows the grain tops.
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    CutSetup s = test_cuts::small_cut(0.03e6, 0.02);  // 10 mm of travel, as before at 2 m/s
    s.speed = TimeProfile::constant(0.5);
    s.material.seed = seed;
    const CutResult r = run_cut(s);
    const double r_min = s.material.radius_min;
    double lo = 1e9, hi = -1e9;
    for (double c : r.series.depth_m) { lo = std::min(lo, c); hi = std::max(hi, c); }
    std::printf("riding, seed %d: mean depth %.3g mm, C in [%.3g, %.3g] mm, cracks %g\n", static_cast<int>(seed),
                1e3 * r.figures.mean_cut_depth_m, 1e3 * lo, 1e3 * hi,
                r.series.cracks_tensile.back() + r.series.cracks_shear.back());
    // On average about zero; single readings from about one grain above (the light cutter hops over a
    // grain it hits) to a fraction of a grain below (it presses into the surface).
    EXPECT_NEAR(r.figures.mean_cut_depth_m, 0.0, 0.25 * r_min) << "seed " << seed;
    EXPECT_NEAR(r.figures.final_cut_depth_m, 0.0, 0.25 * r_min) << "seed " << seed;
    EXPECT_GT(lo, -2.0 * r_min) << "seed " << seed;
    EXPECT_LT(hi, 1.0 * r_min) << "seed " << seed;
  }
}

}  // namespace drillsim::dem::cutting
