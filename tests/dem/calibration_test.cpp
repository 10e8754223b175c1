// Calibration (scene calibrate): scaling moduli, bond strengths and stiffness ratios by one factor
// each hits target E, ν and UCS within the tolerance and keeps the ratios within each group; and
// the shipped calibrated Carthage limestone lands in the design's envelope (E 74–84 GPa,
// ν 0.27–0.32, UCS 97–119 MPa) on its 50 × 100 mm, R_min 1.4 mm specimen (~3 s).
#include <gtest/gtest.h>

#include <cmath>

#include "core/config.hpp"
#include "cutter_dem/genesis/genesis.hpp"
#include "cutter_dem/material/material_config.hpp"
#include "cutter_dem/ucs/calibration.hpp"
#include "ucs_test_util.hpp"

using namespace drillsim;
using namespace drillsim::dem;

namespace {
/// Targets the small specimen can reach from the design defaults (ν ≈ 0.4 there) within 10 steps.
CalibrationTargets reachable_targets() {
  CalibrationTargets t;
  t.youngs_modulus = 70e9;
  t.poisson_ratio = 0.3;
  t.ucs = 90e6;
  t.tolerance = 0.05;
  t.max_iterations = 10;
  return t;
}
}  // namespace

TEST(Calibration, ScalingModuliStrengthsAndStiffnessRatioHitsTargetsKeepingRatios) {
  const Material start;  // design defaults: ν ≈ 0.4 here, far from the target
  const UcsSettings s = test_ucs::small_settings();
  const Specimen sp = make_specimen(GenesisRecipe::of(start, s.width, s.height, s.isotropic_stress));
  CalibrationTargets t = reachable_targets();
  const CalibrationResult r = calibrate(sp, start, s, t);
  ASSERT_TRUE(r.converged) << r.steps.size() << " steps";
  const UcsFigures& f = r.last.figures;
  EXPECT_NEAR(f.youngs_modulus / t.youngs_modulus, 1.0, t.tolerance);
  EXPECT_NEAR(f.poisson_ratio / t.poisson_ratio, 1.0, t.tolerance);
  EXPECT_NEAR(f.ucs / t.ucs, 1.0, t.tolerance);
  // ν came down by lowering k_n/k_s; ratios within each group are kept
  EXPECT_LT(r.material.contact_stiffness_ratio, start.contact_stiffness_ratio);
  EXPECT_DOUBLE_EQ(r.material.contact_modulus / r.material.bond_modulus, start.contact_modulus / start.bond_modulus);
  EXPECT_DOUBLE_EQ(r.material.tensile_strength_mean / r.material.tensile_strength_sd,
                   start.tensile_strength_mean / start.tensile_strength_sd);
  EXPECT_DOUBLE_EQ(r.material.tensile_strength_mean / r.material.shear_strength_mean,
                   start.tensile_strength_mean / start.shear_strength_mean);
  EXPECT_DOUBLE_EQ(r.material.contact_stiffness_ratio / r.material.bond_stiffness_ratio,
                   start.contact_stiffness_ratio / start.bond_stiffness_ratio);
}

TEST(Calibration, SeveralRealisationsMatchTheirMeanFigures) {
  const Material start;
  const UcsSettings s = test_ucs::small_settings();
  Material second = start;
  second.seed = start.seed + 1;
  const Specimen a = make_specimen(GenesisRecipe::of(start, s.width, s.height, s.isotropic_stress));
  const Specimen b = make_specimen(GenesisRecipe::of(second, s.width, s.height, s.isotropic_stress));
  ASSERT_NE(a.x, b.x);  // two packings
  CalibrationTargets t = reachable_targets();
  t.realisations = 2;
  const CalibrationResult r = calibrate({&a, &b}, start, s, t);
  ASSERT_TRUE(r.converged);
  const CalibrationStep& last = r.steps.back();
  ASSERT_EQ(last.per_realisation.size(), 2u);
  EXPECT_NEAR(0.5 * (last.per_realisation[0].ucs + last.per_realisation[1].ucs), last.figures.ucs, 1e-6 * t.ucs);
  EXPECT_NEAR(last.figures.ucs / t.ucs, 1.0, t.tolerance);
  EXPECT_NEAR(last.figures.poisson_ratio / t.poisson_ratio, 1.0, t.tolerance);
  // the first realisation is the scene's own specimen and seed
  EXPECT_EQ(r.last.figures.ucs, last.per_realisation[0].ucs);
}

TEST(Calibration, ShippedCalibratedCarthageLimestoneLandsInTheDesignEnvelopeAt1p4mm) {
  const Config c = Config::load(DRILLSIM_SOURCE_DIR "/configs/materials/carthage_limestone_calibrated.yaml");
  const Material m = read_material(c);
  ASSERT_DOUBLE_EQ(m.radius_min, 1.4e-3);
  const UcsSettings s;  // the UCS scene's defaults: 50 × 100 mm, platens 0.05 m/s
  const Specimen sp = make_specimen(GenesisRecipe::of(m, s.width, s.height, s.isotropic_stress));
  const UcsResult r = run_ucs_test(sp, m, s);
  EXPECT_GT(r.figures.youngs_modulus, 74e9);
  EXPECT_LT(r.figures.youngs_modulus, 84e9);
  EXPECT_GT(r.figures.poisson_ratio, 0.27);
  EXPECT_LT(r.figures.poisson_ratio, 0.32);
  EXPECT_GT(r.figures.ucs, 97e6);
  EXPECT_LT(r.figures.ucs, 119e6);
}
