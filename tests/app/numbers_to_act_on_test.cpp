// Numbers a drilling engineer can act on (issue #13 items 2, 3, 8), end to end: the bit scene at a
// WOB beyond the table with clamping runs (the settled share respects `clamp`), counts and warns;
// a drill scene with WOB or RPM zero is refused naming the key; the drill report's VARD gain over a
// run that does not drill is n/a with the reason, never a huge number.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/coupling/drill_report.hpp"
#include "cli_runner.hpp"

using drillsim::testing::run_drillsim;
namespace fs = std::filesystem;

namespace {
const std::string kScenes = std::string(DRILLSIM_SOURCE_DIR) + "/configs/scenes/";
fs::path scratch(const std::string& name) { return drillsim::testing::fresh_run_dir("numbers", name); }
using drillsim::testing::summary_of;
using drillsim::testing::contains;
}  // namespace

TEST(NumbersToActOn, BitSceneBeyondTheTableWithClampRunsSettledCountsAndWarns) {
  const fs::path d = scratch("clamped");
  const auto r = run_drillsim("run " + kScenes + "bit_8in_carthage.yaml --quiet --no-plots --out " + d.string() +
                              " --set operating.wob=\"2 MN\" --set model.clamp=true");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary_of(d);
  EXPECT_EQ(s.at("status"), "done");
  EXPECT_GT(s.at("table_clamped_queries_force_high").get<long>(), 0);
  EXPECT_GT(s.at("table_clamped_queries_speed_low").get<long>(), 0);
  EXPECT_GT(s.at("table_clamped_work_fraction").get<double>(), 0.5);
  EXPECT_TRUE(s.at("settled_rop_m_per_h").is_number()) << s.at("settled_rop_m_per_h");
  ASSERT_FALSE(s.at("warnings").empty());
  EXPECT_TRUE(contains(s.at("warnings")[0].get<std::string>(), "of the bit's work")) << s.at("warnings");
  EXPECT_TRUE(contains(r.output, "warning: table range:")) << r.output;
  // Without clamping the same point is refused, naming a cutter and the axis.
  const auto strict = run_drillsim("run " + kScenes + "bit_8in_carthage.yaml --quiet --no-plots --out " +
                                   scratch("strict").string() + " --set operating.wob=\"2 MN\" --set model.clamp=false");
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
  EXPECT_TRUE(contains(strict.output, "cutter 1 (")) << strict.output;
  EXPECT_TRUE(contains(strict.output, "force_N_per_m")) << strict.output;
}

TEST(NumbersToActOn, DrillSceneWithWobOrRpmZeroIsRefusedNamingTheKey) {
  const auto wob = run_drillsim("validate " + kScenes + "quickstart.yaml --set operation.wob=\"0 kN\"");
  EXPECT_EQ(wob.exit_code, 2) << wob.output;
  EXPECT_TRUE(contains(wob.output, "operation.wob")) << wob.output;
  EXPECT_FALSE(contains(wob.output, "strictly ascending")) << wob.output;
  const auto rpm = run_drillsim("validate " + kScenes + "quickstart.yaml --set operation.rpm=0");
  EXPECT_EQ(rpm.exit_code, 2) << rpm.output;
  EXPECT_TRUE(contains(rpm.output, "operation.rpm")) << rpm.output;
}

TEST(NumbersToActOn, VardGainOverARunThatDoesNotDrillIsNotApplicable) {
  drillsim::app::DrillReport r;
  r.string_name = "test string";
  r.vard.active = true;
  r.vard.frequency = 16;
  r.vard.amplitude = 30e3;
  r.with_tool.mean_rop = 10.0 / 3600;
  r.with_tool.mse = 300e6;
  drillsim::drillstring::DrillFigures plain;
  plain.mean_rop = 1e-14;  // the cubic table's "no cut" seen through the ODE: not zero, not drilling
  plain.mse = 4.96e23;
  r.without_tool = plain;
  ::testing::internal::CaptureStdout();
  drillsim::app::print_drill_report(r);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_TRUE(contains(out, "VARD gain: n/a (the run without VARD does not drill")) << out;
  EXPECT_FALSE(contains(out, "VARD gain: ROP x")) << out;
  EXPECT_TRUE(contains(out, "n/a (no cut)")) << out;  // its MSE
  EXPECT_FALSE(contains(out, "496000000000000000")) << out;
}
