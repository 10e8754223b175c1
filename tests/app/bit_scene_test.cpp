// scene: bit end to end: the shipped 8.5 in scene writes the summary's figures, the per-ring and
// per-cutter tables (HDF5 and CSV); `drillsim info` gives a table's account; bad input is exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "app/scenes/scene_factories.hpp"
#include "cli_runner.hpp"
#include "core/config.hpp"
#include "core/hdf5_io.hpp"
#include "../test_dir.hpp"

using namespace drillsim;
namespace fs = std::filesystem;

TEST(BitScene, NominalPointWritesSummaryRingAndCutterTables) {
  const fs::path scene = fs::path(DRILLSIM_SOURCE_DIR) / "configs/scenes/bit_8in_carthage.yaml";
  // The synthetic table, stated: its figures (a cut at 60 kN) make the MSE identity below checkable;
  // the scene's own DEM table does not cut at 60 kN (decision 73).
  const Config root = Config::load(scene, {"operating.wob=[60 kN, 90 kN]", "operating.bhp=20 MPa",
                                           "table=" + (fs::path(DRILLSIM_SOURCE_DIR) / "tables/synthetic_carthage.h5").string()});
  root.string("scene");
  auto s = app::make_bit_scene(root);
  root.finish();
  app::RunContext ctx;
  ctx.out_dir = drillsim::testing::process_path("drillsim_bit_scene_test");
  ctx.quiet = true;
  fs::create_directories(ctx.out_dir);
  Summary summary;
  s->run(ctx, summary);
  for (const char* k : {"rop_m_per_h", "tob_N_m", "mse_rotary_Pa", "mse_teale_Pa", "ring_rop_cv", "imbalance_fraction",
                        "uncovered_rings", "wob_N", "rpm", "bhp_Pa", "bit_radius_m", "settled_rop_m_per_h",
                        "settled_ring_rop_cv", "overloaded_cutters", "clamped_queries", "low_speed_queries",
                        "loaded_points_per_second"})
    EXPECT_TRUE(summary.has(k)) << k;
  EXPECT_DOUBLE_EQ(summary.number("wob_N"), 60e3);  // the first point is the nominal one
  EXPECT_DOUBLE_EQ(summary.number("rpm"), 120.0);
  const double A = 3.14159265358979 * std::pow(summary.number("bit_radius_m"), 2);
  const double teale = 60e3 / A + 2 * 3.14159265358979 * 2.0 * summary.number("tob_N_m") /
                                      (A * summary.number("rop_m_per_h") / 3600);
  EXPECT_NEAR(summary.number("mse_teale_Pa"), teale, 1e-6 * teale);
  h5::Reader r(ctx.out_dir / "results.h5");
  EXPECT_EQ(r.read("/layouts/pdc_8.5in_6blade/sweep/wob_N").size(), 2u);
  EXPECT_EQ(r.read("/layouts/pdc_8.5in_6blade/rings/rop_m_per_h").size(), 150u);
  EXPECT_EQ(r.read("/layouts/pdc_8.5in_6blade/cutters/settled_force_N").size(), 42u);
  for (const char* f : {"rings_pdc_8.5in_6blade.csv", "cutters_pdc_8.5in_6blade.csv", "sweep_pdc_8.5in_6blade.csv",
                        "layouts.csv"})
    EXPECT_TRUE(fs::exists(ctx.out_dir / f)) << f;
  fs::remove_all(ctx.out_dir);
}

TEST(BitScene, InfoGivesTheTablesAccountAndBadScenesAreExitTwo) {
  const std::string src = DRILLSIM_SOURCE_DIR;
  const auto info = drillsim::testing::run_drillsim("info " + src + "/tables/synthetic_carthage.h5");
  EXPECT_EQ(info.exit_code, 0) << info.output;
  for (const char* k : {"surrogate table", "force_N_per_m", "bhp_Pa", "cases: 864", "per point (a fixed list)", "consistency: ok", "NOT DEM"})
    EXPECT_NE(info.output.find(k), std::string::npos) << k << "\n" << info.output;
  const auto bad = drillsim::testing::run_drillsim("validate " + src + "/configs/scenes/bit_8in_carthage.yaml --set model.rings=lots");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("model.rings"), std::string::npos) << bad.output;
}

TEST(SyntheticTableScene, TheShippedTableIsWhatItsSceneMakes) {
  // tables/synthetic_carthage.h5 must be reproducible from tables/synthetic_carthage.yaml.
  const fs::path src = DRILLSIM_SOURCE_DIR;
  const fs::path out = drillsim::testing::process_path("drillsim_synthetic_table_test");
  const auto r = drillsim::testing::run_drillsim("run " + (src / "tables/synthetic_carthage.yaml").string() +
                                                 " --quiet --no-plots --out " + out.string() +
                                                 " --set output=" + (out / "t.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  h5::Reader fresh(out / "t.h5"), shipped(src / "tables/synthetic_carthage.h5");
  EXPECT_EQ(fresh.attribute_string("/", "recipe_hash"), shipped.attribute_string("/", "recipe_hash"));
  for (const char* d : {"/mean_cut_depth_m", "/mean_horizontal_force_N_per_m", "/axes/force_N_per_m"})
    EXPECT_EQ(fresh.read(d), shipped.read(d)) << d;
  fs::remove_all(out);
}

// The nominal point on compared tables (`compare_tables`, decision 117): each compared table's ROP,
// torque and MSE are the scene's own figures when the scene reads that table, and the range spans them.
TEST(BitScene, ComparedTablesGiveTheFiguresOfTheSceneOnThatTable) {
  const std::string src = DRILLSIM_SOURCE_DIR;
  const fs::path d = drillsim::testing::fresh_run_dir("bit_scene", "compared");
  const std::string sets = " --quiet --no-plots --set model.interval=none --set model.settle=false";
  const auto both = drillsim::testing::run_drillsim("run " + src + "/configs/scenes/bit_8in_carthage.yaml --out " +
                                                    (d / "both").string() + sets);
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_NE(both.output.find("tables made under other stated choices"), std::string::npos) << both.output;
  const auto s = drillsim::testing::summary_of(d / "both");
  const int compared = s.at("compared_tables").get<int>();
  ASSERT_EQ(compared, 4);
  const auto alone = drillsim::testing::run_drillsim("run " + src + "/configs/scenes/bit_8in_carthage.yaml --out " +
                                                     (d / "alone").string() + sets + " --set table=" + src +
                                                     "/tables/carthage_scratch_fine_flushed.h5 --set compare_tables=[]");
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  const auto a = drillsim::testing::summary_of(d / "alone");
  EXPECT_EQ(s.at("compared_table_2_label").get<std::string>(), "debris flushed");
  for (const char* key : {"rop_m_per_h", "tob_N_m", "mse_teale_Pa"})
    EXPECT_NEAR(s.at(std::string("compared_table_2_") + key).get<double>(), a.at(key).get<double>(),
                1e-9 * a.at(key).get<double>())
        << key;
  std::vector<double> rop{s.at("rop_m_per_h").get<double>()};
  for (int k = 1; k <= compared; ++k) rop.push_back(s.at("compared_table_" + std::to_string(k) + "_rop_m_per_h").get<double>());
  EXPECT_DOUBLE_EQ(s.at("rop_m_per_h_tables_low").get<double>(), *std::min_element(rop.begin(), rop.end()));
  EXPECT_DOUBLE_EQ(s.at("rop_m_per_h_tables_high").get<double>(), *std::max_element(rop.begin(), rop.end()));
  // A compared table that is the scene's own is refused before any work, naming the key.
  const auto own = drillsim::testing::run_drillsim("validate " + src + "/configs/scenes/bit_8in_carthage.yaml --set table=" +
                                                   src + "/tables/carthage_scratch_fine.h5");
  EXPECT_EQ(own.exit_code, 2) << own.output;
  EXPECT_NE(own.output.find("compare_tables"), std::string::npos) << own.output;
}

// With intervals on, each compared table's ROP, torque and MSE intervals are the scene's own when it
// reads that table (decision 120), and the envelope spans the scene's interval and the compared ones.
TEST(BitScene, ComparedTablesCarryTheIntervalsOfTheSceneOnThatTable) {
  const std::string src = DRILLSIM_SOURCE_DIR;
  const fs::path d = drillsim::testing::fresh_run_dir("bit_scene", "compared_intervals");
  const std::string flushed = src + "/tables/carthage_scratch_fine_flushed.h5";
  const std::string sets = " --quiet --no-plots --set model.settle=false";
  const auto both = drillsim::testing::run_drillsim("run " + src + "/configs/scenes/bit_8in_carthage.yaml --out " +
                                                    (d / "both").string() + sets +
                                                    " --set 'compare_tables=[{label: flushed, table: " + flushed + "}]'");
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_NE(both.output.find("over every table's interval"), std::string::npos) << both.output;
  const auto alone = drillsim::testing::run_drillsim("run " + src + "/configs/scenes/bit_8in_carthage.yaml --out " +
                                                     (d / "alone").string() + sets + " --set table=" + flushed +
                                                     " --set compare_tables=[]");
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  const auto s = drillsim::testing::summary_of(d / "both"), a = drillsim::testing::summary_of(d / "alone");
  for (const std::string key : {"rop_m_per_h", "tob_N_m", "mse_teale_Pa"}) {
    for (const char* end : {"_low", "_high"}) {
      const double x = s.at("compared_table_1_" + key + end).get<double>(), y = a.at(key + end).get<double>();
      EXPECT_NEAR(x, y, 1e-9 * std::abs(y)) << key << end;
    }
  }
  for (const std::string key : {"rop_m_per_h", "mse_teale_Pa"}) {
    EXPECT_DOUBLE_EQ(s.at(key + "_tables_envelope_low").get<double>(),
                     std::min(s.at(key + "_low").get<double>(), s.at("compared_table_1_" + key + "_low").get<double>()))
        << key;
    EXPECT_DOUBLE_EQ(s.at(key + "_tables_envelope_high").get<double>(),
                     std::max(s.at(key + "_high").get<double>(), s.at("compared_table_1_" + key + "_high").get<double>()))
        << key;
  }
}
