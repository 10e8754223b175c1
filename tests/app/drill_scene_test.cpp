// scene: drill end to end (short): the shipped lab scene writes results.h5 with the series, the
// events and the per-cutter force profiles F_i(t) = s_i WOB(t), and the summary's figures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/scenes/scene_factories.hpp"
#include "core/config.hpp"
#include "core/hdf5_io.hpp"

using namespace drillsim;

TEST(DrillScene, LabSceneWritesSeriesEventsCutterForcesAndSummary) {
  namespace fs = std::filesystem;
  const fs::path scene = fs::path(DRILLSIM_SOURCE_DIR) / "configs/scenes/drill_lab_vard.yaml";
  const Config root = Config::load(scene, {"time.duration=0.2", "time.steady_after=0.1"});
  root.string("scene");
  auto s = app::make_drill_scene(root);
  root.finish();
  app::RunContext ctx;
  ctx.out_dir = fs::temp_directory_path() / "drillsim_drill_scene_test";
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
  const fs::path out = fs::temp_directory_path() / "drillsim_drill_fail_test";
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
  const fs::path dir = fs::temp_directory_path() / "drillsim_drill_bad";
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "scene: drill\ndrillstring:\n  sections:\n    - {kind: casing, length: 10 m, od: 5 in}\n";
  const auto r = drillsim::testing::run_drillsim("validate " + (dir / "s.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("kind"), std::string::npos) << r.output;
  fs::remove_all(dir);
}
