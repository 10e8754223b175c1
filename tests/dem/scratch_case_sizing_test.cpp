// The scratch sweep's sizing rule (cutter_dem/scratch/scratch_sweep.hpp): the specimen depth is
// max(20 R_max, 6 d), the cut (1 + 5) max(d, l_c) long, the specimen long enough for it; every case
// is a scratch at its own depth that CutSetup::validate() accepts.
#include <gtest/gtest.h>

#include <algorithm>

#include "cutter_dem/scratch/scratch_sweep.hpp"

using drillsim::dem::cutting::CutControl;
using drillsim::dem::scratch::scratch_case;
using drillsim::dem::scratch::ScratchSweepSetup;

TEST(ScratchCaseSizing, SpecimenAndCutScaleWithTheDepthAndValidate) {
  ScratchSweepSetup s;
  s.base.material.radius_min = 1e-3;
  s.base.control = CutControl::Depth;
  const double r_max = s.base.material.radius_min * s.base.material.radius_ratio;
  const double l_c = s.base.cutter.length;
  for (double d : {0.1e-3, 1e-3, 5e-3, 10e-3}) {
    const auto c = scratch_case(s, d);
    EXPECT_EQ(c.control, CutControl::Depth);
    EXPECT_DOUBLE_EQ(c.depth_of_cut, d);
    EXPECT_DOUBLE_EQ(c.specimen.depth, std::max(20 * r_max, 6 * d)) << d;
    EXPECT_DOUBLE_EQ(c.stop.cut_length, 6 * std::max(d, l_c)) << d;
    EXPECT_EQ(c.stop.duration, 0.0);
    EXPECT_GT(c.specimen.length, c.start_offset + c.stop.cut_length) << d;
    EXPECT_EQ(c.threads, 1);
    EXPECT_NO_THROW(c.validate()) << d;
  }
  // The deepest case costs the most: a larger specimen for the same cut length.
  EXPECT_GT(scratch_case(s, 10e-3).specimen.depth, scratch_case(s, 1e-3).specimen.depth);
}
