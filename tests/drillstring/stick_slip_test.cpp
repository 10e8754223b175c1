// Torsional stick-slip: a bit whose torque falls with speed (velocity weakening, static torque
// (1 + κ) times the sliding one) on a long, soft string turned at constant speed from the top
// develops stick-slip — the bit stops and restarts, (max − min)/mean of its speed > 1 — while the
// same string with a speed-independent torque turns steadily (severity → 0).
#include <gtest/gtest.h>

#include "drill_test_support.hpp"
#include "drillstring/drill_figures.hpp"
#include "drillstring/drill_simulation.hpp"

using namespace drill_test;

namespace {
DrillSetup soft_string() {
  DrillSetup s;
  s.string = uniform_string(1500.0, 0.127, 0.1086, 30);  // 5 in drill pipe ...
  Section bha = s.string.sections[0];                     // ... on 100 m of collars
  bha.name = "collars";
  bha.length = 100.0;
  bha.outer_diameter = 0.1714;
  bha.inner_diameter = 0.0714;
  bha.elements = 5;
  s.string.sections.push_back(bha);
  s.top_axial.wob = 80e3;
  s.top_drive.speed = 60 * 2 * M_PI / 60;  // 60 rpm
  s.start = DrillSetup::Start::Rest;      // spun up from rest: the start-up disturbs the string
  s.top_drive.ramp_time = 2.0;
  s.duration = 40.0;
  s.output_interval = 5e-3;
  s.steady_after = 15.0;
  s.solver.rtol = 1e-5;
  return s;
}
DetournayBitParameters bit_parameters() {
  DetournayBitParameters p;
  p.specific_energy = 200e6;
  p.cutting_force_ratio = 0.8;
  p.threshold_wob = 20e3;
  p.weakening_excess = 1.0;
  p.weakening_speed = 5.0;  // torque falls over 0..5 rad/s: steep at 60 rpm
  return p;
}
}  // namespace

TEST(StickSlip, VelocityWeakeningTorqueDevelopsStickSlip) {
  const DrillSetup s = soft_string();
  const VelocityWeakeningBit bit(bit_parameters());
  const DrillModel model(s, bit);
  const DrillResult r = simulate(model);
  const DrillFigures f = drill_figures(model, r);
  EXPECT_GT(f.stick_slip_severity, 1.0);
  EXPECT_GE(f.stick_count, 2) << "the bit stops repeatedly";
  long slips = 0;
  for (const auto& e : r.events) slips += e.kind == DrillEvent::Kind::Slip;
  EXPECT_GE(slips, 2);
  EXPECT_LT(r.energy.residual_fraction(), 1e-3);
}

TEST(StickSlip, SpeedIndependentTorqueTurnsSteadily) {
  DrillSetup s = soft_string();
  s.duration = 60.0;
  s.steady_after = 45.0;
  const DetournayBit bit(bit_parameters());  // same law without the weakening
  const DrillModel model(s, bit);
  const DrillResult r = simulate(model);
  const DrillFigures f = drill_figures(model, r);
  EXPECT_LT(f.stick_slip_severity, 0.1);  // the start-up swing still decaying; stick-slip gives > 1
  EXPECT_EQ(f.stick_count, 0);
}

TEST(StickSlip, SpeedControlledMotorAlsoSticksWithWeakeningBit) {
  DrillSetup s = soft_string();
  s.top_drive.mode = TopDrive::Mode::PiMotor;
  s.duration = 30.0;
  const VelocityWeakeningBit bit(bit_parameters());
  const DrillModel model(s, bit);
  const DrillFigures f = drill_figures(model, simulate(model));
  EXPECT_GT(f.stick_slip_severity, 1.0);
}
