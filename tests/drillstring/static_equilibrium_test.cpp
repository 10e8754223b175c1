// A string lowered from rest onto a bit that does not drill settles where
//   WOB = buoyed weight − hook load,    buoyed weight = Σ m g (1 − ρ_mud/ρ_steel),
// and a steady start is already there at t = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "drill_test_support.hpp"
#include "drillstring/drill_figures.hpp"
#include "drillstring/drill_simulation.hpp"

using namespace drill_test;

namespace {
DrillSetup resting_collar_string() {
  DrillSetup s;
  s.string = uniform_string(300.0, 0.1714, 0.0714, 30);
  s.string.mud_density = 1500.0;
  s.string.damping.mud_axial = 2000.0;  // heavy mud damping: settles within the run
  s.top_axial.mode = TopAxial::Mode::HookLoad;
  s.top_axial.wob = 60e3;
  s.top_drive.speed = 0.0;
  s.contact.stiffness = 1e9;
  s.start = DrillSetup::Start::Rest;
  s.duration = 8.0;
  s.output_interval = 1e-2;
  s.steady_after = 6.0;
  s.solver.rtol = 1e-6;
  return s;
}
}  // namespace

TEST(StaticEquilibrium, WobEqualsBuoyedWeightMinusHookLoad) {
  DrillSetup s = resting_collar_string();
  DetournayBitParameters p;
  p.threshold_wob = 1e9;  // never cuts: ROP = 0
  const DetournayBit bit(p);
  const DrillModel model(s, bit);
  const double A = s.string.sections[0].area();
  const double weight = 7850.0 * A * 300.0 * 9.81 * (1.0 - 1500.0 / 7850.0);
  EXPECT_NEAR(model.chain().total_buoyed_weight(), weight, 1e-9 * weight);
  const DrillResult r = simulate(model);
  const double expected = weight - model.initial_hook_load();
  EXPECT_NEAR(expected, 60e3, 1.0);  // the hook load was chosen for 60 kN
  EXPECT_NEAR(r.series.wob.back(), expected, 1e-3 * expected);
  EXPECT_NEAR(r.series.wob.front(), 0.0, 1e-6);  // started hanging, bit just touching
}

TEST(StaticEquilibrium, SteadyStartIsInEquilibrium) {
  DrillSetup s = resting_collar_string();
  s.start = DrillSetup::Start::Steady;
  s.top_drive.speed = 10.0;
  s.duration = 0.5;
  DetournayBitParameters p;
  const DetournayBit bit(p);
  const DrillModel model(s, bit);
  const DrillResult r = simulate(model);
  for (double w : r.series.wob) EXPECT_NEAR(w, 60e3, 1.0);
  for (double o : r.series.bit_speed) EXPECT_NEAR(o, 10.0, 1e-4);
  EXPECT_NEAR(r.series.rop.back(), model.steady_rop(), 1e-6 * model.steady_rop());
}
