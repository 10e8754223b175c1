// The model has no length of its own. A bonded-particle rock with fixed micro-parameters (strengths
// and stiffnesses in Pa, ratios, friction) and a cutter pushed at a speed V hold no length but those
// the scene gives them — the grains', the specimen's, the cutter's, the held depth. Scaling every one
// of them by λ, every time by λ and the masses per metre of thickness by λ² (speeds and pressures
// unchanged) scales the timestep by λ and leaves every stress as it was: the same packing, the same
// number of steps, forces per metre × λ, so ε = F_h/d and ζ = F_v/F_h are unchanged. Hence the depth
// of cut in grains, d/R_min, is the one variable of a scratch on a given cutter (docs/cutting.md,
// "Depth of cut and grain size are one variable"; decision 123): finer grains at a fixed depth are the
// same scratch as a deeper cut on the same grains.
//
// Genesis is exact under the scaling (the same packing to the bit). The cut is not exact: the closest
// point of a grain on a wall segment is computed from both of the segment's ends, and the side walls'
// top is set 0.02 m (in metres) above the cutter's reach (cut_run.cpp), so their rounding differs after
// scaling; the release stays exact to the bit with those tops scaled too (checked on a copy of the
// cut's walls) and parts at round-off without (after ~300 steps, 1e-9 m by 1,500), after which, as every
// DEM run does, the scaled twin is another realisation of the same cut. So the scratches are compared as the seeds scatter, over three packings.
// Should an absolute length (a tolerance in metres, a fixed bin) decide the cut, the first comparison
// fails; the second shows that d/R_min moves ε well beyond that tolerance.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "cut_test_util.hpp"
#include "cutter_dem/genesis/genesis.hpp"

namespace drillsim::dem::cutting {

namespace {
// Every length of a cut × λ, every time × λ, the cutter's mass per metre × λ².
CutSetup scaled(CutSetup s, double lambda) {
  s.material.radius_min *= lambda;
  s.specimen.length *= lambda;
  s.specimen.depth *= lambda;
  s.start_offset *= lambda;
  s.cutter.height *= lambda;
  s.cutter.length *= lambda;
  s.cutter.chamfer_length *= lambda;
  s.cutter.wear_flat *= lambda;
  s.cutter.blade_height *= lambda;
  s.cutter.disk_radius *= lambda;
  s.cutter.arm_length *= lambda;
  s.cutter.mass *= lambda * lambda;
  s.side_flow.cutter_width *= lambda;
  s.numerics.skin *= lambda;
  s.depth_of_cut *= lambda;
  s.ramp_time *= lambda;
  s.settle_time *= lambda;
  s.output_interval *= lambda;
  s.stop.duration *= lambda;
  s.stop.cut_length *= lambda;
  s.stop.min_duration *= lambda;
  for (double& t : s.snapshot_times) t *= lambda;
  return s;
}

struct Stresses {
  double eps = 0, zeta = 0;  // means over the seeds: ε (Pa), ζ
};

Stresses over_seeds(double lambda_all, double lambda_grains_only, const char* label) {
  Stresses m;
  const std::vector<std::uint64_t> seeds = {1, 2, 3};
  for (std::uint64_t seed : seeds) {
    CutSetup s = scaled(test_cuts::pressed_scratch(seed), lambda_all);
    s.material.radius_min *= lambda_grains_only;
    const CutFigures f = run_cut(s).figures;
    std::printf("%s, seed %llu: eps %.4g MPa, zeta %.3g\n", label, static_cast<unsigned long long>(seed),
                f.specific_energy_Pa / 1e6, f.drag_ratio);
    m.eps += f.specific_energy_Pa / static_cast<double>(seeds.size());
    m.zeta += f.drag_ratio / static_cast<double>(seeds.size());
  }
  return m;
}
}  // namespace

TEST(ScaleFreeModel, GenesisScaledWithItsGrainsAndItsBoxIsTheSamePackingToTheBit) {
  Material m;
  m.radius_min = 1e-3;
  const Specimen a = make_specimen(GenesisRecipe::of(m, 0.07, 0.03, 1e6));
  m.radius_min = 2e-3;
  const Specimen b = make_specimen(GenesisRecipe::of(m, 0.14, 0.06, 1e6));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.touch_a, b.touch_a);  // the same contacts, so the same bonds
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(b.x[k], 2.0 * a.x[k]) << "grain " << k;
    ASSERT_EQ(b.y[k], 2.0 * a.y[k]) << "grain " << k;
    ASSERT_EQ(b.radius[k], 2.0 * a.radius[k]) << "grain " << k;
  }
}

TEST(ScaleFreeModel, AScratchScaledWithItsGrainsGivesTheSameStressesAndOnlyDepthInGrainsMovesThem) {
  const Stresses base = over_seeds(1.0, 1.0, "R_min 1 mm, d 4 mm (d/R_min 4)");
  ASSERT_GT(base.eps, 20e6) << "the scratch should cut (20 MPa on the rock keeps it in contact)";
  const Stresses twice = over_seeds(2.0, 1.0, "R_min 2 mm, d 8 mm, everything x2 (d/R_min 4)");
  const Stresses coarse = over_seeds(1.0, 2.0, "R_min 2 mm, d 4 mm (d/R_min 2)");
  // Scaled together: the same stresses within the three packings' scatter (one packing's ε scatters
  // by ~10 %, so their mean by ~6 %; measured: ε 0.97, ζ 1.07 of the base's).
  EXPECT_NEAR(twice.eps / base.eps, 1.0, 0.12);
  EXPECT_NEAR(twice.zeta / base.zeta, 1.0, 0.2);
  // The grains alone coarsened: half the depth in grains, and ε rises beyond that tolerance (measured
  // 1.23; at 30 MPa the shipped tables' ε rises 1.45x from d/R_min 4 to 2: docs/cutting.md).
  EXPECT_GT(coarse.eps / base.eps, 1.15);
}

}  // namespace drillsim::dem::cutting
