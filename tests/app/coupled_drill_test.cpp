// The coupled drill scene (table -> bit model -> drillstring -> per-cutter DEM): the quickstart's
// steady part agrees with the bit model at the same WOB and RPM; per-cutter forces sum to the bit's
// WOB at every output time; a named cutter's DEM run receives the profile it was given; a missing
// table is bad input before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "core/hdf5_io.hpp"

using drillsim::testing::run_drillsim;
namespace fs = std::filesystem;

namespace {
const std::string kConfigs = std::string(DRILLSIM_SOURCE_DIR) + "/configs/scenes/";

fs::path scratch(const std::string& name) { return drillsim::testing::fresh_run_dir("coupled", name); }
using drillsim::testing::summary_of;
double interp(const std::vector<double>& t, const std::vector<double>& v, double x) {
  if (x <= t.front()) return v.front();
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (x <= t[i]) return v[i - 1] + (x - t[i - 1]) / (t[i] - t[i - 1]) * (v[i] - v[i - 1]);
  }
  return v.back();
}
}  // namespace

TEST(CoupledDrill, QuickstartSteadyPartAgreesWithTheBitModelAndForcesSumToWob) {
  const fs::path d = scratch("quickstart");
  const auto r = run_drillsim("run " + kConfigs + "quickstart.yaml --quiet --no-plots --out " + d.string() +
                              " --set time.duration=8s --set time.steady_after=3s");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("VARD gain"), std::string::npos) << r.output;  // the printed report
  const auto s = summary_of(d);
  EXPECT_FALSE(s.at("ran_dem").get<bool>());  // the table serves: no DEM
  // The run without the tool drills in steady state at the bit model's point (the surface is a
  // tabulated version of the same model, so agreement is to its interpolation error).
  const double bit_rop = s.at("steady_bit_rop_m_per_h").get<double>();
  const double drill_rop = s.at("without_vard_mean_rop_m_per_h").get<double>();
  EXPECT_NEAR(drill_rop, bit_rop, 0.02 * bit_rop);
  EXPECT_NEAR(s.at("without_vard_wob_mean_N").get<double>(), 80e3, 0.01 * 80e3);

  const drillsim::h5::Reader h(d / "results.h5");
  std::vector<std::size_t> shape;
  const auto F = h.read("/cutters/force_N", &shape);
  const auto wob = h.read("/series/wob_N");
  ASSERT_EQ(shape.size(), 2u);
  ASSERT_EQ(shape[1], wob.size());
  EXPECT_EQ(shape[0], static_cast<std::size_t>(s.at("bit_cutters").get<int>()));
  double worst = 0;
  for (std::size_t k = 0; k < wob.size(); ++k) {
    double sum = 0;
    for (std::size_t i = 0; i < shape[0]; ++i) sum += F[i * shape[1] + k];
    worst = std::max(worst, std::abs(sum - wob[k]) / std::max(1.0, std::abs(wob[k])));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(CoupledDrill, NamedCutterDemRunReceivesItsProfile) {
  const fs::path d = scratch("dem_check");
  const auto r = run_drillsim("run " + kConfigs + "drill_dem_check.yaml --quiet --no-plots --out " + d.string() +
                              " --set time.duration=4s --set time.steady_after=2s --set dem_check.window=0.01s"
                              " --set dem_check.cut.stop.duration=0.01s --set dem_check.cutters=[12] --set operation.bhp=0MPa");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary_of(d);
  EXPECT_TRUE(s.at("ran_dem").get<bool>());
  const drillsim::h5::Reader h(d / "dem_check.h5");
  const auto pt = h.read("/cutter_12/profile_time_s");
  const auto pf = h.read("/cutter_12/profile_force_N_per_m");
  const auto dt = h.read("/cutter_12/dem_time_s");
  const auto df = h.read("/cutter_12/dem_applied_force_N_per_m");
  ASSERT_GT(dt.size(), 10u);
  // The DEM's applied force is the profile (sampled over each output interval).
  double worst = 0, scale = 0;
  for (double f : pf) scale = std::max(scale, f);
  for (std::size_t k = 0; k < dt.size(); ++k) worst = std::max(worst, std::abs(df[k] - interp(pt, pf, dt[k])));
  EXPECT_LT(worst, 0.02 * scale) << "largest difference " << worst << " N/m";
  // Both estimates are reported side by side (their agreement is a physics question of the cut
  // scene, checked there, not a property of the coupling).
  EXPECT_TRUE(s.contains("dem_check_cutter12_depth_dem_m"));
  EXPECT_GT(s.at("dem_check_cutter12_depth_quasi_static_m").get<double>(), 0.0);
  EXPECT_TRUE(s.contains("dem_check_cutter12_dem_minus_quasi_static_fraction"));
}

TEST(CoupledDrill, NamedCutterScratchIsHeldToTheTablesDepthAlongItsProfile) {
  // The DEM check on a scratch table (drill_dem_check_scratch.yaml, shortened and on coarser grains): the
  // cutter's DEM scratch follows the depth the table gives along the drill run, and the summary compares
  // forces — the DEM's thrust against the force the string applied, its F_h against the table's.
  const fs::path d = scratch("dem_check_scratch");
  const auto r = run_drillsim("run " + kConfigs + "drill_dem_check_scratch.yaml --quiet --no-plots --out " + d.string() +
                              " --set time.duration=4s --set time.steady_after=2s --set dem_check.window=0.008s"
                              " --set dem_check.cut.stop.duration=0.008s --set dem_check.cutters=[42]"
                              " --set dem_check.cut.specimen.radius_min=1mm --set dem_check.cut.specimen.length=60mm");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary_of(d);
  EXPECT_EQ(s.at("dem_check_cutter42_control").get<std::string>(), "depth");
  const drillsim::h5::Reader h(d / "dem_check.h5");
  const auto pt = h.read("/cutter_42/profile_time_s");
  const auto pd = h.read("/cutter_42/profile_depth_m");
  const auto dt = h.read("/cutter_42/dem_time_s");
  const auto dd = h.read("/cutter_42/dem_held_depth_m");
  ASSERT_GT(dt.size(), 10u);
  ASSERT_EQ(dd.size(), dt.size());
  // The tip is where the table's depth puts it (sampled between steps: within 1 % of the mean depth).
  double worst = 0, mean = 0;
  for (double x : pd) mean += x / static_cast<double>(pd.size());
  ASSERT_GT(mean, 0.0);
  for (std::size_t k = 0; k < dt.size(); ++k) worst = std::max(worst, std::abs(dd[k] - interp(pt, pd, dt[k])));
  EXPECT_LT(worst, 0.01 * mean) << "largest gap " << worst << " m, mean depth " << mean << " m";
  // Forces compared, each against its reference: thrust vs the applied force, F_h vs the table's.
  const double applied = s.at("dem_check_cutter42_mean_force_N_per_m").get<double>();
  const double thrust = s.at("dem_check_cutter42_thrust_dem_N_per_m").get<double>();
  EXPECT_GT(applied, 0.0);
  EXPECT_NEAR(s.at("dem_check_cutter42_thrust_dem_minus_applied_fraction").get<double>(), thrust / applied - 1.0, 1e-9);
  const double fh_q = s.at("dem_check_cutter42_horizontal_force_quasi_static_N_per_m").get<double>();
  EXPECT_GT(fh_q, 0.0);
  EXPECT_NEAR(s.at("dem_check_cutter42_horizontal_force_dem_minus_quasi_static_fraction").get<double>(),
              s.at("dem_check_cutter42_horizontal_force_dem_N_per_m").get<double>() / fh_q - 1.0, 1e-9);
}

TEST(CoupledDrill, MissingTableIsBadInputBeforeAnyWork) {
  // A scene that does not name the table scene does not allow building its table.
  const fs::path d = scratch("missing");
  const auto r = run_drillsim("run " + kConfigs + "drill_layout_comparison.yaml --quiet --out " + d.string() +
                              " --set bit.table=/nonexistent/table.h5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bit.table"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no table file /nonexistent/table.h5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("table_scene"), std::string::npos) << r.output;  // says how to allow it
  EXPECT_FALSE(fs::exists(d / "summary.json"));
  EXPECT_FALSE(fs::exists(d / "results.h5"));
}

// A scene that names the table scene of a missing table makes the table first (a DEM sweep), then
// drills; run again, it finds the table holding the same recipe and reuses it without a DEM run.
TEST(CoupledDrill, MissingTableIsMadeByItsTableSceneAndThenReused) {
  const fs::path d = scratch("build_missing");
  const fs::path table = d / "made.h5";
  const std::string tiny = std::string(DRILLSIM_SOURCE_DIR) + "/tests/app/data/table_tiny.yaml";
  const std::string sets = " --set time.duration=2s --set time.steady_after=1s" +
                           std::string(" --set bit.table=") + table.string() + " --set bit.table_scene=" + tiny +
                           " --set bit.table_scene.output=" + table.string() +
                           " --set bit.table_scene.work_dir=" + (d / "runs").string();
  const auto validate = run_drillsim("validate " + kConfigs + "quickstart.yaml" + sets);
  ASSERT_EQ(validate.exit_code, 0) << validate.output;
  EXPECT_NE(validate.output.find("table to be made first"), std::string::npos) << validate.output;
  EXPECT_FALSE(fs::exists(table));  // validate does no work

  const auto first = run_drillsim("run " + kConfigs + "quickstart.yaml --quiet --no-plots --out " + (d / "first").string() + sets);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_TRUE(fs::exists(table));
  const auto s1 = summary_of(d / "first");
  EXPECT_TRUE(s1.at("ran_dem_table_sweep").get<bool>());
  EXPECT_EQ(s1.at("table_runs_ran").get<int>(), 4);
  EXPECT_GT(s1.at("table_seconds").get<double>(), 0.0);
  EXPECT_GT(s1.at("ode_seconds").get<double>(), 0.0);
  const auto written = fs::last_write_time(table);

  const auto second = run_drillsim("run " + kConfigs + "quickstart.yaml --quiet --no-plots --out " + (d / "second").string() + sets);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  const auto s2 = summary_of(d / "second");
  EXPECT_FALSE(s2.at("ran_dem_table_sweep").get<bool>());
  EXPECT_TRUE(s2.at("table_reused").get<bool>());
  EXPECT_EQ(s2.at("table_runs_ran").get<int>(), 0);
  EXPECT_EQ(fs::last_write_time(table), written);  // not rewritten
  EXPECT_EQ(s2.at("table_recipe_hash"), s1.at("table_recipe_hash"));
}

// The table a scene names and the table its table scene writes must be the same file.
TEST(CoupledDrill, TableAndTableSceneThatDisagreeAreBadInput) {
  const fs::path d = scratch("disagree");
  const std::string tiny = std::string(DRILLSIM_SOURCE_DIR) + "/tests/app/data/table_tiny.yaml";
  const auto r = run_drillsim("validate " + kConfigs + "quickstart.yaml --set bit.table_scene=" + tiny +
                              " --set bit.table_scene.output=" + (d / "a.h5").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bit.table"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("table scene writes"), std::string::npos) << r.output;
}

// Layouts compared in the same string: each compared layout's figures are those of the same scene
// run with that layout alone, and the first is the scene's own run.
TEST(CoupledDrill, ComparedLayoutsGiveTheFiguresOfTheirOwnRuns) {
  const fs::path d = scratch("layouts");
  const std::string scene = kConfigs + "drill_lab_bits_vard.yaml";
  const std::string sets = " --quiet --no-plots --set time.duration=0.8s --set time.steady_after=0.3s";
  const auto both = run_drillsim("run " + scene + " --out " + (d / "both").string() + sets);
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_NE(both.output.find("layouts in the same string"), std::string::npos) << both.output;
  const auto alone = run_drillsim("run " + scene + " --out " + (d / "alone").string() + sets +
                                  " --set bit.layout=" + std::string(DRILLSIM_SOURCE_DIR) + "/configs/bits/lab_5cutter_55mm.yaml --set bit.compare_layouts=[]");
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  const auto s = summary_of(d / "both"), a = summary_of(d / "alone");
  EXPECT_EQ(s.at("layouts_compared").get<int>(), 2);
  EXPECT_EQ(s.at("layout_1_name").get<std::string>(), "lab_2cutter_36mm");
  EXPECT_EQ(s.at("layout_2_name").get<std::string>(), "lab_5cutter_55mm");
  EXPECT_DOUBLE_EQ(s.at("layout_1_mean_rop_m_per_h").get<double>(), s.at("mean_rop_m_per_h").get<double>());
  for (const char* key : {"mean_rop_m_per_h", "mse_Pa", "tob_mean_N_m", "stick_slip_severity", "steady_bit_rop_m_per_h"}) {
    const double x = s.at(std::string("layout_2_") + key).get<double>(), y = a.at(key).get<double>();
    EXPECT_NEAR(x, y, 1e-9 * std::abs(y) + 1e-12) << key;
  }
  EXPECT_NEAR(s.at("layout_2_without_vard_mean_rop_m_per_h").get<double>(),
              a.at("without_vard_mean_rop_m_per_h").get<double>(), 1e-9 * a.at("without_vard_mean_rop_m_per_h").get<double>());
}

// Tables compared in the same string (`bit.compare_tables`, decision 117): each compared table's
// figures are those of the same scene run on that table alone; the ranges hold the scene's own
// figures and every compared one's; the gain's "changes side" flag and warning follow the gains.
TEST(CoupledDrill, ComparedTablesGiveTheFiguresOfTheirOwnRunsAndTheirRange) {
  const fs::path d = scratch("compared_tables");
  const std::string sets = " --quiet --no-plots --set time.duration=4s --set time.steady_after=2s --set bit.model.interval=none";
  const auto both = run_drillsim("run " + kConfigs + "quickstart.yaml --out " + (d / "both").string() + sets);
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_NE(both.output.find("tables made under other stated choices"), std::string::npos) << both.output;
  const auto s = summary_of(d / "both");
  const int compared = s.at("compared_tables").get<int>();
  ASSERT_EQ(compared, 4);
  EXPECT_EQ(s.at("compared_table_1_label").get<std::string>(), "debris kept (2D pile)");
  const std::string kept = std::string(DRILLSIM_SOURCE_DIR) + "/tables/carthage_scratch_fine.h5";
  const auto alone = run_drillsim("run " + kConfigs + "quickstart.yaml --out " + (d / "alone").string() + sets +
                                  " --set bit.table=" + kept + " --set bit.table_scene=" + kConfigs +
                                  "table_carthage_scratch_fine.yaml --set bit.compare_tables=[]");
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  const auto a = summary_of(d / "alone");
  EXPECT_FALSE(a.at("ran_dem_table_sweep").get<bool>());  // the shipped table is current: reused
  EXPECT_FALSE(a.contains("compared_tables"));
  for (const char* key : {"mean_rop_m_per_h", "tob_mean_N_m", "without_vard_mean_rop_m_per_h", "vard_rop_gain"}) {
    const double x = s.at(std::string("compared_table_1_") + key).get<double>(), y = a.at(key).get<double>();
    EXPECT_NEAR(x, y, 1e-9 * std::abs(y)) << key;
  }
  // The ranges span the scene's own figure and the compared ones, and nothing wider.
  for (const std::string key : {"mean_rop_m_per_h", "without_vard_mean_rop_m_per_h", "vard_rop_gain"}) {
    std::vector<double> v{s.at(key).get<double>()};
    for (int k = 1; k <= compared; ++k) v.push_back(s.at("compared_table_" + std::to_string(k) + "_" + key).get<double>());
    EXPECT_DOUBLE_EQ(s.at(key + "_tables_low").get<double>(), *std::min_element(v.begin(), v.end())) << key;
    EXPECT_DOUBLE_EQ(s.at(key + "_tables_high").get<double>(), *std::max_element(v.begin(), v.end())) << key;
  }
  const bool sides = s.at("vard_rop_gain_tables_low").get<double>() < 1.0 && s.at("vard_rop_gain_tables_high").get<double>() > 1.0;
  EXPECT_EQ(s.at("vard_rop_gain_changes_side_across_tables").get<bool>(), sides);
  bool warned = false;
  for (const auto& w : s.at("warnings")) warned = warned || w.get<std::string>().find("modelling choice") != std::string::npos;
  EXPECT_EQ(warned, sides);
}

// A compared table carries its own interval (decision 120): the same as the scene's when run on that
// table alone; the envelope is the min/max over the scene's own interval and the compared ones; the
// count of gain intervals holding 1 follows them.
TEST(CoupledDrill, ComparedTablesCarryTheIntervalsOfTheirOwnRunsAndTheirEnvelope) {
  const fs::path d = scratch("compared_intervals");
  const std::string kept = std::string(DRILLSIM_SOURCE_DIR) + "/tables/carthage_scratch_fine.h5";
  const std::string sets = " --quiet --no-plots --set time.duration=4s --set time.steady_after=2s";
  const auto both = run_drillsim("run " + kConfigs + "quickstart.yaml --out " + (d / "both").string() + sets +
                                 " --set 'bit.compare_tables=[{label: kept, table: " + kept + "}]'");
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_NE(both.output.find("over every table's interval"), std::string::npos) << both.output;
  const auto alone = run_drillsim("run " + kConfigs + "quickstart.yaml --out " + (d / "alone").string() + sets +
                                  " --set bit.table=" + kept + " --set bit.table_scene=" + kConfigs +
                                  "table_carthage_scratch_fine.yaml --set bit.compare_tables=[]");
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  const auto s = summary_of(d / "both"), a = summary_of(d / "alone");
  int holds = 0;
  for (const std::string key : {"mean_rop_m_per_h", "without_vard_mean_rop_m_per_h", "vard_rop_gain"}) {
    for (const char* end : {"_low", "_high"}) {
      const double x = s.at("compared_table_1_" + key + end).get<double>(), y = a.at(key + end).get<double>();
      EXPECT_NEAR(x, y, 1e-9 * std::abs(y)) << key << end;
    }
    const double lo = std::min(s.at(key + "_low").get<double>(), s.at("compared_table_1_" + key + "_low").get<double>());
    const double hi = std::max(s.at(key + "_high").get<double>(), s.at("compared_table_1_" + key + "_high").get<double>());
    EXPECT_DOUBLE_EQ(s.at(key + "_tables_envelope_low").get<double>(), lo) << key;
    EXPECT_DOUBLE_EQ(s.at(key + "_tables_envelope_high").get<double>(), hi) << key;
    EXPECT_LE(lo, s.at(key + "_tables_low").get<double>()) << key;   // the envelope holds the centrals' range
    EXPECT_GE(hi, s.at(key + "_tables_high").get<double>()) << key;
  }
  for (const std::string p : {"", "compared_table_1_"}) {
    holds += s.at(p + "vard_rop_gain_low").get<double>() <= 1.0 && s.at(p + "vard_rop_gain_high").get<double>() >= 1.0;
  }
  EXPECT_EQ(s.at("vard_rop_gain_interval_holds_1_tables").get<int>(), holds);
}

// A compared table is checked before any work: it must exist, differ from the scene's own and have a
// unique label.
TEST(CoupledDrill, ComparedTablesThatAreMissingRepeatedOrTheScenesOwnAreBadInput) {
  const std::string tables = std::string(DRILLSIM_SOURCE_DIR) + "/tables/";
  const std::string own = tables + "carthage_scratch_fine_side_flow.h5", kept = tables + "carthage_scratch_fine.h5";
  const auto missing = run_drillsim("validate " + kConfigs + "quickstart.yaml --set 'bit.compare_tables=[{label: x, table: " +
                                    tables + "no_such.h5}]'");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("bit.compare_tables"), std::string::npos) << missing.output;
  const auto same = run_drillsim("validate " + kConfigs + "quickstart.yaml --set 'bit.compare_tables=[{label: x, table: " + own + "}]'");
  EXPECT_EQ(same.exit_code, 2) << same.output;
  EXPECT_NE(same.output.find("scene's own table"), std::string::npos) << same.output;
  const auto twice = run_drillsim("validate " + kConfigs + "quickstart.yaml --set 'bit.compare_tables=[{label: x, table: " + kept +
                                  "}, {label: x, table: " + kept + "}]'");
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("names two compared tables"), std::string::npos) << twice.output;
}

// The tool's WOB swing read against a table made from scratches (decision 118): the trough and peak
// are the steady window's mean ∓ half its peak-to-peak, and what they read of the table's ends is what
// the same scene reads at the nominal point when its WOB is the trough (or the peak) itself.
TEST(CoupledDrill, TheSwingsTroughAndPeakReadTheTableAsTheSameWobWouldAtTheNominalPoint) {
  const fs::path d = scratch("swing");
  const std::string sets = " --quiet --no-plots --set time.duration=4s --set time.steady_after=2s"
                           " --set bit.model.interval=none --set bit.compare_tables=[] --set compare_without_vard=false";
  const auto swing = run_drillsim("run " + kConfigs + "quickstart.yaml --out " + (d / "swing").string() + sets);
  ASSERT_EQ(swing.exit_code, 0) << swing.output;
  const auto s = summary_of(d / "swing");
  const double mean = s.at("wob_mean_N").get<double>(), p2p = s.at("wob_peak_to_peak_N").get<double>();
  ASSERT_GT(p2p, 1e3);  // the tool swings the WOB
  EXPECT_NEAR(s.at("wob_swing_trough_N").get<double>(), mean - 0.5 * p2p, 1e-6 * mean);
  EXPECT_NEAR(s.at("wob_swing_peak_N").get<double>(), mean + 0.5 * p2p, 1e-6 * mean);
  for (const char* end : {"trough", "peak"}) {
    const double wob = s.at(std::string("wob_swing_") + end + "_N").get<double>();
    const fs::path o = d / end;
    const auto at = run_drillsim("run " + kConfigs + "quickstart.yaml --out " + o.string() + sets +
                                 " --set vard.amplitude=0kN --set operation.wob=" + std::to_string(wob) + "N");
    ASSERT_EQ(at.exit_code, 0) << at.output;
    const auto a = summary_of(o);
    EXPECT_FALSE(a.contains("wob_swing_trough_N")) << "no swing without the tool's amplitude";
    const std::string key = std::string(end) == "trough" ? "below_shallowest_scratch" : "above_deepest_scratch";
    const std::string suffix = std::string(end) == "trough" ? "_at_wob_trough" : "_at_wob_peak";
    EXPECT_EQ(s.at("table_" + key + "_queries" + suffix).get<int>(), a.at("table_" + key + "_queries").get<int>()) << end;
    EXPECT_NEAR(s.at("table_" + key + "_work_fraction" + suffix).get<double>(),
                a.at("table_" + key + "_work_fraction").get<double>(), 1e-9)
        << end;
  }
  bool warned = false;
  for (const auto& w : s.at("warnings")) warned = warned || w.get<std::string>().find("table ends in the swing") != std::string::npos;
  EXPECT_EQ(warned, s.at("table_below_shallowest_scratch_queries_at_wob_trough").get<int>() > 0 ||
                        s.at("table_above_deepest_scratch_queries_at_wob_peak").get<int>() > 0);
}
