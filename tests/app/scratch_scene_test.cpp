// scene: scratch — a tiny sweep (2 depths) writes scratch_sweep.csv with its columns and one row
// per depth, results.h5, and a summary with the analysis keys, ε > 0 and finite at both depths; a
// depth deeper than the cutter's face, an empty depths list and a range with min > max are refused
// (exit 2) naming `depths` before any work starts; the sweep is the same with 1 and 2 threads. The
// shipped scratch scene validates.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

using drillsim::testing::run_drillsim;
namespace fs = std::filesystem;

namespace {

const std::string kTiny = std::string(DRILLSIM_SOURCE_DIR) + "/tests/app/data/scratch_tiny.yaml";

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(ScratchScene, TinySweepWritesOneRowPerDepthAndTheAnalysis) {
  const fs::path out = fs::temp_directory_path() / ("drillsim_scratch_test_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = run_drillsim("run " + kTiny + " --quiet --no-plots --threads 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = lines_of(out / "scratch_sweep.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "depth_m,specific_energy_Pa,specific_energy_stderr_Pa,drag_ratio,mean_horizontal_force_N_per_m,"
                     "mean_vertical_force_N_per_m");
  double last_depth = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::stringstream ss(rows[i]);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 6u) << rows[i];
    EXPECT_GT(v[0], last_depth) << "rows ascend in depth";
    last_depth = v[0];
    EXPECT_TRUE(std::isfinite(v[1]) && v[1] > 0) << "specific energy: " << rows[i];
    EXPECT_NEAR(v[1], v[4] / v[0], 1e-6 * v[1]) << "eps = F_h / (w d), w = 1 m";
  }
  EXPECT_NEAR(last_depth, 4e-3, 1e-12);
  EXPECT_TRUE(fs::exists(out / "results.h5"));
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("scene").get<std::string>(), "scratch");
  EXPECT_EQ(s.at("cases").get<int>(), 2);
  EXPECT_EQ(s.at("cases_failed").get<int>(), 0);
  for (const char* k : {"ductile_specific_energy_Pa", "ductile_drag_ratio", "transition_depth_m", "notes",
                        "sweep_wall_seconds", "particle_steps_per_second", "cases_depth_m", "cases_specific_energy_Pa"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_GT(s.at("ductile_specific_energy_Pa").get<double>(), 0.0);
  EXPECT_EQ(s.at("cases_depth_m").size(), 2u);
  // the transition in grains (decision 123): the depth over R_min, or null with the depth
  ASSERT_TRUE(s.contains("transition_depth_over_grain_radius"));
  if (s.at("transition_depth_m").is_number())
    EXPECT_NEAR(s.at("transition_depth_over_grain_radius").get<double>(),
                s.at("transition_depth_m").get<double>() / s.at("radius_min_m").get<double>(), 1e-9);
  else
    EXPECT_TRUE(s.at("transition_depth_over_grain_radius").is_null());
  fs::remove_all(out);
}

TEST(ScratchScene, SameSweepWithOneAndTwoThreads) {
  // Each case is independent and deterministic: the CSV is the same bit for bit with 1 and 2 threads.
  std::vector<std::vector<std::string>> csv;
  for (int threads : {1, 2}) {
    const fs::path out = fs::temp_directory_path() /
                         ("drillsim_scratch_threads_" + std::to_string(::getpid()) + "_" + std::to_string(threads));
    fs::remove_all(out);
    const auto r = run_drillsim("run " + kTiny + " --quiet --no-plots --threads " + std::to_string(threads) +
                                " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    csv.push_back(lines_of(out / "scratch_sweep.csv"));
    fs::remove_all(out);
  }
  ASSERT_EQ(csv[0].size(), 3u);
  EXPECT_EQ(csv[0], csv[1]);
}

TEST(ScratchScene, BadDepthsAreRefusedNamingTheKey) {
  struct Case { const char* sets; const char* why; };
  for (const Case& c : {Case{"--set 'depths=[2 mm, 40 mm]'", "buries the cutter"},  // the face is 13 mm (no blade unless the scene asks)
                        Case{"--set 'depths=[]'", "at least one"},
                        Case{"--set 'depths={min: 5 mm, max: 1 mm, count: 3}'", "above"}}) {
    const auto r = run_drillsim("validate " + kTiny + " " + c.sets);
    EXPECT_EQ(r.exit_code, 2) << c.sets << ": " << r.output;
    EXPECT_NE(r.output.find("depths"), std::string::npos) << c.sets << ": " << r.output;
    EXPECT_NE(r.output.find(c.why), std::string::npos) << c.sets << ": " << r.output;
  }
}

TEST(ScratchScene, KeysTheSweepSetsAreRefusedInTheBaseCut) {
  // The depth, the specimen's size and the stop rule are the sweep's: given in the base cut they are
  // refused, naming the key, rather than silently replaced.
  for (const char* sets : {"--set cut.loading.depth=1mm", "--set cut.specimen.length=100mm"}) {
    const auto r = run_drillsim("validate " + kTiny + " " + sets);
    EXPECT_EQ(r.exit_code, 2) << sets << ": " << r.output;
    EXPECT_NE(r.output.find("remove this key"), std::string::npos) << sets << ": " << r.output;
  }
  const fs::path dir = fs::temp_directory_path() / ("drillsim_scratch_keys_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string src = DRILLSIM_SOURCE_DIR;
  std::ofstream(dir / "stop.yaml") << "scene: scratch\ncut:\n  material: " << src
                                   << "/configs/materials/carthage_limestone.yaml\n  cutter: " << src
                                   << "/configs/cutters/pdc_13mm_20deg.yaml\n  loading: {speed: 2 m/s}\n"
                                   << "  stop: {duration: 0.01 s}\ndepths: [1 mm]\n";
  const auto r = run_drillsim("validate " + (dir / "stop.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cut.stop"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(ScratchScene, ShippedScratchSceneValidates) {
  const auto r = run_drillsim("validate " + std::string(DRILLSIM_SOURCE_DIR) + "/configs/scenes/scratch_carthage.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}
