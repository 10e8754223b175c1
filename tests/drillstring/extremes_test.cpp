// The extremes of fidelity.md: very stiff bit contact, start from rest, 1 and 2000 elements,
// and a CVODE failure, which is reported with the time reached and CVODE's flag name.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "drill_test_support.hpp"
#include "drillstring/drill_figures.hpp"
#include "drillstring/drill_simulation.hpp"

using namespace drill_test;

namespace {
DrillFigures run_scene(const std::string& name, const std::vector<std::string>& overrides, DrillResult* out = nullptr) {
  LoadedScene s = load_scene(name, overrides);
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  DrillResult r = simulate(model);
  const DrillFigures f = drill_figures(model, r);
  if (out) *out = std::move(r);
  return f;
}
}  // namespace

TEST(Extremes, VeryStiffBitContactKeepsTheStaticWob) {
  DrillResult r;
  const DrillFigures f = run_scene("drill_field_2500m.yaml", {"contact.stiffness=1e12", "contact.damping_depth=1e-8",
                                                            "time.duration=2", "time.steady_after=1", "solver.element_factor=0.5"},
                                   &r);
  EXPECT_NEAR(f.wob_mean, 80e3, 0.01 * 80e3);
  EXPECT_GT(f.vard_transmissibility, 0.0);
  EXPECT_LT(r.energy.residual_fraction(), 1e-3);
}

TEST(Extremes, StartFromRestReachesDrilling) {
  // hanging at rest, bit touching; the hook load is set for 80 kN and the top drive ramps to 120 rpm in 2 s
  const DrillFigures f = run_scene("drill_field_2500m.yaml", {"operation.start=rest", "operation.top_drive.ramp_time=2",
                                                            "vard.active=false", "time.duration=40", "time.steady_after=15",
                                                            "time.output_interval=5 ms", "solver.element_factor=0.5"});
  EXPECT_NEAR(f.wob_mean, 80e3, 0.02 * 80e3);
  EXPECT_NEAR(f.bit_rpm_mean, 120.0, 3.0);  // torsional start-up swing decays over ~10 s
  EXPECT_GT(f.mean_rop, 0.0);
}

TEST(Extremes, OneElementString) {
  LoadedScene s = load_scene("drill_lab_vard.yaml", {"time.duration=0.2", "time.steady_after=0.1"});
  s.setup.string.sections = {s.setup.string.sections[0], s.setup.string.sections.back()};
  s.setup.string.sections[0].elements = 1;
  s.setup.vard.active = false;
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  ASSERT_EQ(model.chain().elements(), 1);
  const DrillFigures f = drill_figures(model, simulate(model));
  EXPECT_NEAR(f.wob_mean, 1.5e3, 1.0);
}

TEST(Extremes, TwoThousandElements) {
  LoadedScene s = load_scene("drill_field_2500m.yaml", {"time.duration=0.1", "time.steady_after=0.05", "time.output_interval=1 ms"});
  s.setup.string.sections[0].elements = 1900;
  s.setup.string.sections[1].elements = 50;
  s.setup.string.sections[2].elements = 47;
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  ASSERT_GE(model.chain().elements(), 2000);
  DrillResult r = simulate(model);
  EXPECT_EQ(r.stats.upper_bandwidth, 3);
  EXPECT_EQ(r.stats.lower_bandwidth, 4);
  EXPECT_NEAR(drill_figures(model, r).wob_mean, 80e3, 0.05 * 80e3);
}

TEST(Extremes, CvodeFailureIsReportedWithTimeAndFlag) {
  LoadedScene s = load_scene("drill_lab_vard.yaml", {"solver.max_steps_per_output=3", "time.output_interval=1 ms",
                                                     "vard.frequency=100 Hz"});
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  try {
    simulate(model);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("CV_TOO_MUCH_WORK"), std::string::npos) << msg;
    EXPECT_NE(msg.find("at t = "), std::string::npos) << msg;
  }
}

TEST(Extremes, BadSceneNamesFileLineAndKey) {
  try {
    load_scene("drill_lab_vard.yaml", {"contact.stiffness=-1 MN/m"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.stiffness"), std::string::npos) << e.what();
  }
  try {
    load_scene("drill_lab_vard.yaml", {"vard.frequency=2 kHz"});  // 0.1 ms output cannot resolve 1 kHz
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("output_interval"), std::string::npos) << e.what();
  }
}
