// scene: drill end to end (short): the shipped lab scene writes results.h5 with the series, the
// events and the per-cutter force profiles F_i(t) = s_i WOB(t), and the summary's figures.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/scenes/scene_factories.hpp"
#include "core/config.hpp"
#include "core/hdf5_io.hpp"
#include "../test_dir.hpp"

using namespace drillsim;

TEST(DrillScene, LabSceneWritesSeriesEventsCutterForcesAndSummary) {
  namespace fs = std::filesystem;
  const fs::path scene = fs::path(DRILLSIM_SOURCE_DIR) / "configs/scenes/drill_lab_vard.yaml";
  const Config root = Config::load(scene, {"time.duration=0.2", "time.steady_after=0.1"});
  root.string("scene");
  auto s = app::make_drill_scene(root);
  root.finish();
  app::RunContext ctx;
  ctx.out_dir = drillsim::testing::process_path("drillsim_drill_scene_test");
  ctx.quiet = true;
  fs::create_directories(ctx.out_dir);
  Summary summary;
  s->run(ctx, summary);
  for (const char* k : {"mean_rop_m_per_h", "wob_mean_N", "wob_amplitude_N", "vard_transmissibility", "bounce_count",
                        "time_off_bottom_s", "stick_slip_severity", "energy_residual_fraction", "realtime_factor",
                        "solver_steps"})
    EXPECT_TRUE(summary.has(k)) << k;
  EXPECT_NEAR(summary.number("wob_mean_N"), 1500.0, 15.0);
  h5::Reader r(ctx.out_dir / "results.h5");
  std::vector<std::size_t> shape;
  const auto F = r.read("/cutters/force_N", &shape);
  const auto wob = r.read("/series/wob_N");
  ASSERT_EQ(shape.size(), 2u);
  EXPECT_EQ(shape[0], 4u);
  EXPECT_EQ(shape[1], wob.size());
  EXPECT_NEAR(F[3 * shape[1] + 7], 0.3 * wob[7], 1e-9);
  EXPECT_TRUE(r.exists("/events/time_s"));
  EXPECT_TRUE(r.exists("/series/vard_force_N"));
  fs::remove_all(ctx.out_dir);
}

#include "cli_runner.hpp"

TEST(DrillScene, ShippedDrillScenesValidate) {
  for (const char* s : {"drill_lab_vard.yaml", "drill_field_2500m.yaml", "drill_field_stick_slip.yaml"}) {
    const auto r = drillsim::testing::run_drillsim(std::string("validate ") + DRILLSIM_SOURCE_DIR + "/configs/scenes/" + s);
    EXPECT_EQ(r.exit_code, 0) << s << ": " << r.output;
  }
}

TEST(DrillScene, CvodeFailureExitsOneWithTheReasonInTheSummary) {
  namespace fs = std::filesystem;
  const fs::path out = drillsim::testing::process_path("drillsim_drill_fail_test");
  fs::remove_all(out);
  const auto r = drillsim::testing::run_drillsim(std::string("run ") + DRILLSIM_SOURCE_DIR +
                                                 "/configs/scenes/drill_lab_vard.yaml --quiet --no-plots --out " + out.string() +
                                                 " --set solver.max_steps_per_output=3");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.output;
  std::ifstream in(out / "summary.json");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("\"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("CV_TOO_MUCH_WORK"), std::string::npos) << summary;
  fs::remove_all(out);
}

TEST(DrillScene, UnknownSectionKindIsBadInputNamingTheKey) {
  namespace fs = std::filesystem;
  const fs::path dir = drillsim::testing::process_path("drillsim_drill_bad");
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "scene: drill\ndrillstring:\n  sections:\n    - {kind: casing, length: 10 m, od: 5 in}\n";
  const auto r = drillsim::testing::run_drillsim("validate " + (dir / "s.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("kind"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// Speed work on the drillstring solver keeps the quickstart's answers (issue 17, item 3; the field
// and stick-slip scenes: tests/drillstring/drill_regression_test.cpp, which states the rule). Pinned:
// the quickstart shortened to 8 s (steady from 3 s) on its present table (re-pinned at each new shipped
// table; first pinned on the unmodified solver, revision 8dad3bb).
// Tolerance: twice the larger of the distance to rtol 1e-7 and the spread under atol × 0.9 / 1.1,
// at least 2e-4. Measured on the fine scratch table (rtol 1e-4 / 1e-7 / atol ×0.9 / ×1.1): ROP with the
// tool 46.2388 / 46.2207 / 46.2448 / 46.2374 m/h; WOB amplitude 20925 / 21038 / 20897 / 20954 N;
// transmissibility 0.69751 / 0.70125 / 0.69658 / 0.69847; stick-slip severity 0.34145 / 0.33832 /
// 0.33929 / 0.33926 (so 1.9e-2); WOB mean 80028.9 N and the run without the tool (ROP 49.0908 m/h,
// WOB 80 kN) alike in all.
// The table bit's multilinear kinks make the figures move more with atol than the analytic bit's.
TEST(DrillScene, QuickstartKeepsItsFiguresWithAndWithoutTheTool) {
  namespace fs = std::filesystem;
  const fs::path scene = fs::path(DRILLSIM_SOURCE_DIR) / "configs/scenes/quickstart.yaml";
  const Config root = Config::load(scene, {"time.duration=8", "time.steady_after=3"});
  root.string("scene");
  auto s = app::make_drill_scene(root);
  root.finish();
  app::RunContext ctx;
  ctx.out_dir = drillsim::testing::process_path("drillsim_drill_scene_quickstart_test");
  ctx.quiet = true;
  fs::create_directories(ctx.out_dir);
  Summary summary;
  s->run(ctx, summary);
  ASSERT_FALSE(summary.json().at("ran_dem_table_sweep").get<bool>()) << "the shipped table serves";
  auto expect_within = [&](const char* key, double pinned, double relative) {
    EXPECT_NEAR(summary.number(key), pinned, relative * std::abs(pinned)) << key;
  };
  // Pinned on the shipped fine table made from scratches with the loose pile capped at the 3D side-flow
  // height (tables/carthage_scratch_fine_side_flow.h5, R_min 0.5 mm, decisions 106, 115, 116: the quickstart's
  // cutters read its measured scratches, none below the shallowest; 33 log forces, decision 112). On the same
  // scratches with the pile kept (tables/carthage_scratch_fine.h5, the default before decision 116) the figures
  // were 42.16200 / 47.58200 m/h, WOB amplitude 21009.47 N, transmissibility 0.700316, stick-slip 0.3968541; on
  // carthage_scratch.h5 (R_min 1 mm, rule `extend`, 9 forces) 7.5648 / 2.5922 m/h, carthage_coarse.h5 (local
  // damping) 0.7206 / 0.4310 m/h.
  expect_within("mean_rop_m_per_h", 54.15758, 1e-2);
  expect_within("wob_mean_N", 79959.32, 2e-4);
  expect_within("wob_amplitude_N", 20792.66, 1.6e-2);
  expect_within("vard_transmissibility", 0.693089, 1.6e-2);
  expect_within("stick_slip_severity", 0.1740996, 1.9e-2);
  expect_within("without_vard_mean_rop_m_per_h", 49.26813, 2e-4);
  expect_within("without_vard_wob_mean_N", 80000.0, 2e-4);
}
