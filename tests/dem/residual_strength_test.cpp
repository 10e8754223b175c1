// The residual strength of the bonded rock (ucs_analysis.hpp): what a confined specimen carries long
// after its peak. A cut drives the rock ahead of the cutter through its peak to large strain, so at a
// depth of many grains its specific energy follows this figure rather than the peak (docs/cutting.md,
// "The resolved cut works against the broken rock's strength").
//   Law: with disks whose broken bonds leave bare contacts (Potyondy & Cundall 2004) the confined rock
//   softens to a residual well below its peak (free rolling of round grains); a broken bond that keeps
//   its faces (Potyondy 2012's flat-joint element, bond_interface.hpp) keeps the broken rock interlocked,
//   and the residual stays far higher. Measured with this test's settings (R_min 1 mm, σ3 30 MPa, seeds
//   1–3, 2026-12-18): peak / residual 191 / 80, 189 / 83, 210 / 90 MPa with bare contacts (0.42–0.44 of
//   the peak) and 322 / 200, 262 / 160, 307 / 234 MPa with faces (0.61–0.76); the faces' residual 1.9–2.6×
//   the bare contacts'.
#include <gtest/gtest.h>

#include <cstdio>

#include "cutter_dem/genesis/genesis.hpp"
#include "cutter_dem/ucs/ucs_run.hpp"
#include "ucs_test_util.hpp"

using namespace drillsim::dem;

TEST(ResidualStrengthReading, IsTheMeanStressOverTheLastPartOfTheStrainWellPastThePeak) {
  UcsCurve c;
  for (int k = 0; k <= 100; ++k) {
    const double e = 0.0005 * k;  // to 5 %
    c.axial_strain.push_back(e);
    // a peak of 200 at 0.5 %, then 80 from 2 % on: the window (3–5 %) reads 80
    c.axial_stress.push_back(e <= 0.005 ? 200e6 * e / 0.005 : (e < 0.02 ? 200e6 - 120e6 * (e - 0.005) / 0.015 : 80e6));
  }
  UcsFigures f;
  f.strain_at_half_peak = 0.0025;  // the rising branch's half-peak point
  const ResidualStrength r = residual_strength(c, f);
  ASSERT_TRUE(r.reached);
  EXPECT_NEAR(r.stress, 80e6, 1.0);
  EXPECT_NEAR(r.from_strain, 0.03, 1e-12);
  EXPECT_NEAR(r.to_strain, 0.05, 1e-12);
  // a curve that stops before 10× the strain at half the peak has no residual
  c.axial_strain.resize(49);
  c.axial_stress.resize(49);
  EXPECT_FALSE(residual_strength(c, f).reached);
}

namespace {

struct Strengths {
  double peak = 0, residual = 0;
};

Strengths confined_test(bool faces, std::uint64_t seed) {
  Material m;
  m.radius_min = 1e-3;
  m.seed = seed;
  m.broken_interface = faces;
  UcsSettings s = test_ucs::small_settings(30e6);
  s.post_peak_fraction = 0.01;  // run on to large strain
  s.max_axial_strain = 0.05;
  const Specimen sp = make_specimen(GenesisRecipe::of(m, s.width, s.height, s.isotropic_stress));
  const UcsResult r = run_ucs_test(sp, m, s);
  EXPECT_TRUE(r.residual.reached) << "seed " << seed << ": " << r.stop_reason;
  std::printf("%s, seed %d: peak %.0f MPa, residual %.0f MPa\n", faces ? "faces" : "bare contacts",
              static_cast<int>(seed), r.figures.ucs / 1e6, r.residual.stress / 1e6);
  return {r.figures.ucs, r.residual.stress};
}

}  // namespace

TEST(ResidualStrength, BrokenBondsThatKeepTheirFacesKeepTheConfinedRockStrongAfterItsPeak) {
  double bare_ratio = 0, faces_ratio = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Strengths bare = confined_test(false, seed);
    const Strengths faces = confined_test(true, seed);
    // still frictional: the residual is above the confinement
    EXPECT_GT(bare.residual, 30e6) << "seed " << seed;
    // the faces' residual well above the bare contacts' on every packing (measured 1.9–2.6×)
    EXPECT_GT(faces.residual, 1.5 * bare.residual) << "seed " << seed;
    bare_ratio += bare.residual / bare.peak / 3;
    faces_ratio += faces.residual / faces.peak / 3;
  }
  // bare contacts soften to well below the peak (measured 0.43 over three packings); the faces keep
  // most of it (0.66)
  EXPECT_LT(bare_ratio, 0.6);
  EXPECT_GT(faces_ratio, 0.55);
}
