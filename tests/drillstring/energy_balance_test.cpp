// Energy in (top drive, hook, VARD tool) = dissipated (string and mud dampers, surface dampers,
// bit–rock) + change of stored energy (kinetic, strain, gravity, contact, line and drive springs).
// The flows are CVODES quadratures; what is left is the integration error, which shrinks with rtol.
#include <gtest/gtest.h>

#include "drill_test_support.hpp"
#include "drillstring/drill_simulation.hpp"

using namespace drill_test;

namespace {
double residual(const std::vector<std::string>& overrides) {
  LoadedScene s = load_scene("drill_field_2500m.yaml", overrides);
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  const DrillResult r = simulate(model);
  if (s.setup.vard.active) {
    EXPECT_NE(r.energy.integrated[kVardIn], 0.0);
  }
  return r.energy.residual_fraction();
}
const std::vector<std::string> kShort = {"time.duration=3", "time.steady_after=1", "solver.element_factor=0.5"};
std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
}  // namespace

TEST(EnergyBalance, ClosesWithVardToolAndShrinksWithTolerance) {
  const double loose = residual(with(kShort, {"solver.rtol=1e-4"}));
  const double tight = residual(with(kShort, {"solver.rtol=1e-7"}));
  EXPECT_LT(loose, 1e-3);
  EXPECT_LT(tight, 1e-5);
  EXPECT_LT(tight, loose);
}

TEST(EnergyBalance, ClosesWithAutoDrillerAndPiMotorFromRest) {
  const double r = residual(with(kShort, {"solver.rtol=1e-6", "operation.start=rest", "operation.hook.mode=auto_driller",
                                          "operation.hook.line_damping=2e4", "operation.top_drive.mode=pi_motor",
                                          "operation.top_drive.ramp_time=1"}));
  EXPECT_LT(r, 1e-4);
}

TEST(EnergyBalance, ClosesWithBlockFeed) {
  EXPECT_LT(residual(with(kShort, {"solver.rtol=1e-6", "operation.hook.mode=block_speed", "operation.hook.line_damping=1e4"})), 1e-4);
}
