// A frame-invariant scratch stays in contact with the rock once a small fluid pressure acts on the
// rock's surface: the pressure, kept out of cracks narrower than the fluid model's bridging width
// (surface_pressure.hpp), presses the chips back onto the rock, where at zero pressure they leave
// and the cutter then cuts air (docs/cutting.md, "A little pressure holds the chips"). The small test
// scratch (R_min 1 mm, 70 x 30 mm, 6 mm cutter, d = 2 mm, 10 ms at 2 m/s), relative damping α 0.7.
#include <gtest/gtest.h>

#include <cstdio>

#include "cut_test_util.hpp"

namespace drillsim::dem::cutting {

namespace {
struct ScratchContact {
  double out_of_contact = 0.0;  // share of samples after the entry with F_h below 5 % of UCS·d
  double specific_energy = 0.0; // ε, Pa
};

ScratchContact frame_invariant_scratch(double bhp) {
  CutSetup s = test_cuts::small_cut(1.0);
  s.control = CutControl::Depth;
  s.depth_of_cut = 2e-3;
  s.numerics.damping = DampingKind::Relative;
  s.bhp = TimeProfile::constant(bhp);
  const CutResult r = run_cut(s);
  const double threshold = 0.05 * 100e6 * s.depth_of_cut;  // 5 % of a 100 MPa rock's UCS over the cut
  long n = 0, out = 0;
  for (std::size_t k = 0; k < r.series.size(); ++k) {
    if (r.series.time_s[k] < 2e-3) continue;  // the entry: the first 4 mm of cut
    ++n;
    out += r.series.force_horizontal_N_per_m[k] < threshold;
  }
  ScratchContact c;
  c.out_of_contact = n > 0 ? static_cast<double>(out) / static_cast<double>(n) : 1.0;
  c.specific_energy = r.figures.specific_energy_Pa;
  std::printf("BHP %.3g MPa: out of contact %.2f, eps %.3g MPa\n", bhp / 1e6, c.out_of_contact, c.specific_energy / 1e6);
  return c;
}
}  // namespace

TEST(CutPressure, ASmallFluidPressureKeepsAFrameInvariantScratchInContactWithTheRock) {
  const ScratchContact dry = frame_invariant_scratch(0.0), wet = frame_invariant_scratch(5e6);
  EXPECT_GT(dry.out_of_contact, 0.4) << "at zero pressure the chips leave and the cutter cuts air";
  EXPECT_LT(wet.out_of_contact, 0.15) << "5 MPa on the surface should keep the chips, and the cutter, on the rock";
  EXPECT_GT(wet.specific_energy, 3.0 * dry.specific_energy);
}

}  // namespace drillsim::dem::cutting
