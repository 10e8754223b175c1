// As CVODE's tolerance tightens the figures converge: their distance from a tight reference
// falls with rtol, and at the default rtol (1e-4) the WOB amplitude is within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "drill_test_support.hpp"
#include "drillstring/drill_figures.hpp"
#include "drillstring/drill_simulation.hpp"

using namespace drill_test;

namespace {
DrillFigures run(double rtol) {
  LoadedScene s = load_scene("drill_field_2500m.yaml", {"time.duration=4", "time.steady_after=2", fmt::format("solver.rtol={:g}", rtol),
                                                        "solver.element_factor=0.5"});
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  return drill_figures(model, simulate(model));
}
}  // namespace

TEST(ToleranceConvergence, FiguresConvergeAsRtolTightens) {
  const DrillFigures ref = run(1e-8);
  const DrillFigures loose = run(1e-3), mid = run(1e-4), tight = run(1e-6);
  auto err = [&](const DrillFigures& f) { return std::abs(f.wob_amplitude / ref.wob_amplitude - 1.0); };
  EXPECT_LT(err(mid), 1e-2);
  EXPECT_LT(err(tight), err(loose));
  EXPECT_LT(err(tight), 1e-3);
  EXPECT_NEAR(tight.mean_rop, ref.mean_rop, 1e-4 * ref.mean_rop);
  EXPECT_NEAR(tight.stick_slip_severity, ref.stick_slip_severity, 1e-2 * ref.stick_slip_severity);
}
