// In 2D the cut rock cannot pass the cutter's sides: at a bottomhole pressure the loose grains a
// frame-invariant scratch breaks off stay on the face and heap up ahead of it, and the cutter pushes
// that pile as well as cutting the rock. Removing the loose debris above the original surface
// (loading.debris: above_surface, what the mud does to a real cutter's cuttings) takes that push away:
// F_h falls and the thrust a depth needs falls less (docs/fidelity.md, "Simulated time": 3 mm, 30 MPa,
// 320 mm of cut, F_h 500-675 kN/m kept against 410 flushed). The small test scratch (R_min 1 mm,
// 70 x 30 mm, 6 mm cutter, d = 2 mm, 20 ms at 2 m/s), relative damping α 0.7, 30 MPa.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cut_test_util.hpp"

namespace drillsim::dem::cutting {

namespace {
struct PileScratch {
  CutFigures figures;
  double removed = 0;  // grains removed by the debris rule by the end
};

PileScratch scratch_at_30_mpa(DebrisRule debris, SideFlow side_flow = {}, double duration = 0.02) {
  CutSetup s = test_cuts::small_cut(1.0, duration);
  s.specimen.length = 0.08;
  s.control = CutControl::Depth;
  s.depth_of_cut = 2e-3;
  s.numerics.damping = DampingKind::Relative;
  s.bhp = TimeProfile::constant(30e6);
  s.debris = debris;
  s.side_flow = side_flow;
  const CutResult r = run_cut(s);
  const double removed = r.series.particles_removed.empty() ? 0.0 : r.series.particles_removed.back();
  std::printf("debris %s: F_h %.4g +- %.2g kN/m, thrust %.4g +- %.2g kN/m, removed %.0f\n", debris_rule_name(debris),
              r.figures.mean_horizontal_force_N_per_m / 1e3, r.figures.mean_horizontal_force_stderr_N_per_m / 1e3,
              r.figures.mean_thrust_N_per_m / 1e3, r.figures.mean_thrust_stderr_N_per_m / 1e3, removed);
  return {r.figures, removed};
}
}  // namespace

TEST(CutPile, AtPressureTheLoosePileAheadOfThe2DCutterCarriesPartOfFhAndFlushingItTakesThatPushAway) {
  const PileScratch kept = scratch_at_30_mpa(DebrisRule::keep), flushed = scratch_at_30_mpa(DebrisRule::above_surface);
  EXPECT_GT(flushed.removed, kept.removed + 10);
  // The fall is more than twice the two means' standard errors combined (measured: 468 ± 51 against 276 ± 40
  // kN/m, three of them), and at least a fifth of the kept F_h.
  const CutFigures &k = kept.figures, &f = flushed.figures;
  const double se = std::hypot(k.mean_horizontal_force_stderr_N_per_m, f.mean_horizontal_force_stderr_N_per_m);
  EXPECT_GT(k.mean_horizontal_force_N_per_m - f.mean_horizontal_force_N_per_m, 2.0 * se);
  EXPECT_LT(f.mean_horizontal_force_N_per_m, 0.8 * k.mean_horizontal_force_N_per_m);
}

// side_flow's cap reaches the cut: with a cap above anything the 2 mm scratch lifts it is the kept run and with a
// vanishing cap the flushed run, to the bit (the same trajectory, the same grains removed). 10 ms of the scratch.
TEST(CutPile, SideFlowIsTheKeptRunUnderAHighCapAndTheFlushedRunUnderAVanishingOne) {
  const double tiny = 1e-9, steep = 1.5707;  // rad: a cap of 3 nm; tan(steep) ~ 1e4, a cap of ~65 m
  const PileScratch kept = scratch_at_30_mpa(DebrisRule::keep, {}, 0.01);
  const PileScratch flushed = scratch_at_30_mpa(DebrisRule::above_surface, {}, 0.01);
  const PileScratch high = scratch_at_30_mpa(DebrisRule::side_flow, {0.013, steep}, 0.01);
  const PileScratch low = scratch_at_30_mpa(DebrisRule::side_flow, {0.013, tiny}, 0.01);
  ASSERT_GT(flushed.removed, kept.removed);  // the flushed run did remove grains in 10 ms, so the two differ
  EXPECT_EQ(high.removed, kept.removed);
  EXPECT_EQ(high.figures.mean_horizontal_force_N_per_m, kept.figures.mean_horizontal_force_N_per_m);
  EXPECT_EQ(low.removed, flushed.removed);
  EXPECT_EQ(low.figures.mean_horizontal_force_N_per_m, flushed.figures.mean_horizontal_force_N_per_m);
}

}  // namespace drillsim::dem::cutting
