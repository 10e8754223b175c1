// `drillsim info SCENE.yaml` (issue #13 item 1): a bit or drill scene prints the per-cutter force per
// width, cutter speed and BHP ranges it will ask of its table, whether the table covers each axis
// (inside, below or above by how much) and a one-line verdict on clamping; nothing is run. And one
// answer per question (item 7): a bit scene that names no table reads the shipped DEM table; every
// output made from the synthetic table says so in its first line, in `table_kind` and in `warnings`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_runner.hpp"

using drillsim::testing::contains;
using drillsim::testing::run_drillsim;
using drillsim::testing::summary_of;
namespace fs = std::filesystem;

namespace {
const std::string kSrc = DRILLSIM_SOURCE_DIR;
const std::string kScenes = kSrc + "/configs/scenes/";
const std::string kSynthetic = " --set table=" + kSrc + "/tables/synthetic_carthage.h5";
fs::path scratch(const std::string& name) { return drillsim::testing::fresh_run_dir("scene_info", name); }

/// The line of `text` that contains `part` ("" when none).
std::string line_with(const std::string& text, const std::string& part) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (contains(l, part)) return l;
  return "";
}
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

/// A bit scene that names no table: three cutters at 50-100 mm on the 8.5 in bit, 20 kN, 120 rpm, 20 MPa.
fs::path scene_without_table(const fs::path& dir) {
  const fs::path f = dir / "bit_no_table.yaml";
  std::ofstream(f) << "scene: bit\n"
                      "layout: {name: three, bit_diameter: 8.5 in, defaults: {diameter: 13 mm, back_rake: 20 deg},\n"
                      "         cutters: [{radius: 50 mm, angle: 0 deg, blade: 1}, {radius: 75 mm, angle: 120 deg, "
                      "blade: 2},\n"
                      "                   {radius: 100 mm, angle: 240 deg, blade: 3}]}\n"
                      "operating: {wob: 20 kN, rpm: 120 rpm, bhp: 20 MPa}\n"
                      "model: {settle: false, interval: none}\n";
  return f;
}
}  // namespace

TEST(SceneInfo, BitSceneWhoseRangeLiesInsideTheDemTableIsCovered) {
  // f = 20 kN / 3 / 13 mm = 0.51 MN/m, V = 1.1-2.7 m/s at 240 rpm, BHP 20 MPa: inside the shipped scratch
  // table's 0.02-1 MN/m, 1-3.5 m/s, 5-45 MPa.
  const fs::path scene = scene_without_table(scratch("covered"));
  const auto r = run_drillsim("info " + scene.string() + " --set operating.rpm=240");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "carthage_scratch_fine_side_flow.h5")) << r.output;  // the default table is the DEM's
  EXPECT_TRUE(contains(r.output, "table kind: dem")) << r.output;
  for (const char* axis : {"force per width", "cutter speed", "BHP  "})
    EXPECT_TRUE(contains(line_with(r.output, axis), ": inside")) << axis << "\n" << r.output;
  EXPECT_TRUE(contains(line_with(r.output, "force per width"), "asked 0.513 .. 0.513 MN/m")) << r.output;
  EXPECT_TRUE(contains(r.output, "clamped look-ups: none")) << r.output;
  EXPECT_FALSE(contains(r.output, "BELOW") || contains(r.output, "ABOVE")) << r.output;
}

TEST(SceneInfo, BitSceneBeyondTheTablesForceAxisNamesTheAxisAndTheSide) {
  const auto r = run_drillsim("info " + kScenes + "bit_8in_carthage.yaml --set operating.wob=\"2 MN\" --set model.clamp=false");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string force = line_with(r.output, "force per width");
  EXPECT_TRUE(contains(force, "ABOVE by")) << r.output;
  EXPECT_TRUE(contains(force, "an error: model.clamp is false")) << r.output;
  EXPECT_TRUE(contains(r.output, "the run stops: look-ups outside the table where clamping is not allowed (force "
                                 "per width above")) << r.output;
  // With clamping the same look-ups are clamped, and said so.
  const auto c = run_drillsim("info " + kScenes + "bit_8in_carthage.yaml --set operating.wob=\"2 MN\" --set model.clamp=true");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_TRUE(contains(c.output, "clamped look-ups: yes (force per width above")) << c.output;
}

TEST(SceneInfo, DrillSceneReportsWhatItsResponseSurfaceAsksOfTheTable) {
  const auto r = run_drillsim("info " + kScenes + "quickstart.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "the response surface (41 WOB x 30 rpm points at the BHP)")) << r.output;
  EXPECT_TRUE(contains(r.output, "carthage_scratch_fine_side_flow.h5")) << r.output;
  // 12-300 rpm against a table of 1-3.5 m/s: the near-axis rings below (read at 1 m/s, counted).
  const std::string speed = line_with(r.output, "cutter speed");
  EXPECT_TRUE(contains(speed, "BELOW by")) << r.output;
  // A table made from scratches says where its values are the origin's line or a held scratch.
  EXPECT_TRUE(contains(r.output, "made from scratches: below the shallowest scratch's thrust")) << r.output;
  EXPECT_TRUE(contains(r.output, "clamped look-ups: yes (")) << r.output;
  EXPECT_TRUE(contains(line_with(r.output, "BHP  "), "asked 30.3 .. 30.3 MPa")) << r.output;
}

TEST(SceneInfo, AnHdf5FileTakesNoOverridesAndAnotherSceneKindSaysItReadsNoTable) {
  const auto h = run_drillsim("info " + kSrc + "/tables/carthage_coarse.h5 --set a=1");
  EXPECT_EQ(h.exit_code, 2) << h.output;
  const auto u = run_drillsim("info " + kScenes + "ucs_carthage.yaml");
  EXPECT_EQ(u.exit_code, 0) << u.output;
  EXPECT_TRUE(contains(u.output, "reads no surrogate table")) << u.output;
}

TEST(OneAnswerPerQuestion, BitSceneWithoutATableRunsOnTheDemTable) {
  const fs::path d = scratch("dem_default");
  const auto r = run_drillsim("run " + scene_without_table(d).string() + " --quiet --no-plots --out " + (d / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary_of(d / "out");
  EXPECT_EQ(s.at("table_kind"), "dem");
  EXPECT_TRUE(contains(s.at("table").get<std::string>(), "carthage_scratch_fine_side_flow.h5")) << s.at("table");
  EXPECT_FALSE(contains(r.output, "SYNTHETIC")) << r.output;
}

TEST(OneAnswerPerQuestion, EveryOutputOfTheSyntheticTableSaysSoInItsFirstLine) {
  const fs::path d = scratch("synthetic_bit");
  const auto r = run_drillsim("run " + kScenes + "bit_8in_carthage.yaml --no-plots --threads 1 --out " + d.string() +
                              kSynthetic + " --set model.settle=false --set model.interval=none");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(first_line(r.output), "SYNTHETIC")) << r.output;
  EXPECT_TRUE(contains(line_with(r.output, "=== drillsim bit report"), "SYNTHETIC")) << r.output;
  const auto s = summary_of(d);
  EXPECT_EQ(s.at("table_kind"), "synthetic");
  ASSERT_FALSE(s.at("warnings").empty());
  EXPECT_TRUE(contains(s.at("warnings")[0].get<std::string>(), "SYNTHETIC table")) << s.at("warnings");
  // The drill scene over the synthetic table (the lab bits), short.
  const fs::path dd = scratch("synthetic_drill");
  const auto q = run_drillsim("run " + kScenes + "drill_lab_bits_vard.yaml --no-plots --threads 1 --out " + dd.string() +
                              " --set time.duration=0.4s --set time.steady_after=0.2s --set compare_without_vard=false"
                              " --set bit.model.interval=none");
  ASSERT_EQ(q.exit_code, 0) << q.output;
  EXPECT_TRUE(contains(first_line(q.output), "SYNTHETIC")) << q.output;
  EXPECT_TRUE(contains(line_with(q.output, "=== drillsim report"), "SYNTHETIC")) << q.output;
  const auto t = summary_of(dd);
  EXPECT_EQ(t.at("table_kind"), "synthetic");
  EXPECT_TRUE(contains(t.at("warnings")[0].get<std::string>(), "SYNTHETIC table")) << t.at("warnings");
}

TEST(SceneInfo, ATableMadeFromScratchesShowsItsScratchesAndItsNotedCases) {
  const auto r = run_drillsim("info " + kSrc + "/tables/carthage_scratch.h5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "made from 3 scratches (depth control) per column")) << r.output;
  // One line per (speed, BHP) column with each scratch's thrust and F_h.
  EXPECT_TRUE(contains(line_with(r.output, "speed_m_per_s=1, bhp_Pa=3e+07"), "1.5 mm: ")) << r.output;
  EXPECT_TRUE(contains(r.output, "done case(s) carry a note")) << r.output;
  EXPECT_TRUE(contains(r.output, "below the shallowest scratch")) << r.output;
}
