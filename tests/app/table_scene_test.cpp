// scene: table — a table with the same recipe is reused, not recomputed; a sweep killed with
// SIGKILL and started again redoes only the unfinished runs and ends with the same table; a
// 2-process MPI sweep gives the same table as a 1-process one; two sweeps of one table at once
// without MPI share the cases; a failed case is recorded and the sweep goes on.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "core/scratch_table.hpp"
#include "core/surrogate_table.hpp"

using drillsim::SurrogateTable;
using drillsim::testing::run_drillsim;
namespace fs = std::filesystem;

extern char** environ;

namespace {

const std::string kScene = std::string(DRILLSIM_SOURCE_DIR) + "/tests/app/data/table_tiny.yaml";

fs::path scratch(const std::string& name) { return drillsim::testing::fresh_run_dir("table", name); }

std::string sets(const fs::path& dir, const std::string& extra = "") {
  return " --quiet --no-plots --out " + (dir / "out").string() + " --set output=" + (dir / "t.h5").string() +
         " --set work_dir=" + (dir / "runs").string() + extra;
}

nlohmann::json summary_of(const fs::path& dir) {
  std::ifstream in(dir / "out" / "summary.json");
  return nlohmann::json::parse(in);
}

void expect_same_table(const fs::path& a, const fs::path& b) {
  const SurrogateTable ta = SurrogateTable::read(a), tb = SurrogateTable::read(b);
  ASSERT_EQ(ta.case_count(), tb.case_count());
  EXPECT_EQ(ta.recipe_hash, tb.recipe_hash);
  for (std::size_t i = 0; i < ta.case_count(); ++i) {
    EXPECT_EQ(ta.case_info(i).status, tb.case_info(i).status) << i;
    if (ta.is_missing(i)) continue;
    EXPECT_EQ(ta.values(i).cut_depth_m, tb.values(i).cut_depth_m) << i;  // bit for bit
    EXPECT_EQ(ta.values(i).horizontal_force_N_per_m, tb.values(i).horizontal_force_N_per_m) << i;
  }
}

// The uninterrupted one-process table, made once per test process (ctest runs each test in its own
// process, several at a time, so the folder is named by the process id).
const fs::path& reference_table() {
  static const fs::path ref = [] {
    const fs::path d = scratch("reference-" + std::to_string(::getpid()));
    const auto r = run_drillsim("run " + kScene + sets(d, " --threads 2"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d / "t.h5";
  }();
  return ref;
}

std::size_t run_files(const fs::path& dir) {
  std::size_t n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir))  // finished runs (run_NNNNNN.json), not claims
    n += e.path().filename().string().rfind("run_", 0) == 0 && e.path().extension() == ".json" ? 1 : 0;
  return n;
}

}  // namespace

TEST(TableScene, SameRecipeIsReusedNotRecomputed) {
  const fs::path ref = reference_table();
  const fs::path d = scratch("reuse");
  fs::copy_file(ref, d / "t.h5");
  const auto r = run_drillsim("run " + kScene + sets(d));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary_of(d);
  EXPECT_TRUE(s.at("reused").get<bool>());
  EXPECT_EQ(s.at("runs_ran").get<int>(), 0);
  EXPECT_FALSE(s.contains("runs_resumed"));
  // A different recipe (another seed) is a new table.
  const auto r2 = run_drillsim("run " + kScene + sets(d, " --set seed=4 --set grid.bhp=[0]"));
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_FALSE(summary_of(d).at("reused").get<bool>());
  EXPECT_NE(SurrogateTable::read(d / "t.h5").recipe_hash, SurrogateTable::read(ref).recipe_hash);
}

TEST(TableScene, KilledSweepResumesToTheSameTable) {
  const fs::path ref = reference_table();
  const fs::path d = scratch("killed");
  const std::string bin = std::string(DRILLSIM_BINARY_DIR) + "/drillsim";
  const std::vector<std::string> args = {bin, "run", kScene, "--quiet", "--no-plots", "--threads", "1",
                                         "--out", (d / "out").string(), "--set", "output=" + (d / "t.h5").string(),
                                         "--set", "work_dir=" + (d / "runs").string()};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, bin.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (run_files(d / "runs") < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::size_t done_before = run_files(d / "runs");
  ASSERT_GE(done_before, 1u);
  ASSERT_LT(done_before, 4u) << "the sweep finished before it could be killed";
  EXPECT_FALSE(fs::exists(d / "t.h5"));  // no half-written table
  const auto r = run_drillsim("run " + kScene + sets(d));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary_of(d);
  EXPECT_EQ(s.at("runs_resumed").get<std::size_t>(), done_before);
  EXPECT_EQ(s.at("runs_ran").get<std::size_t>(), 4 - done_before);
  expect_same_table(ref, d / "t.h5");
}

// Two runs that need the same table at once, without MPI (here two table runs into their own
// folders): they share the cases through the run folder's claims, the first out of work waits for
// the other's cases, both end with exit 0 and the same table, and every case is cut once.
TEST(TableScene, TwoSweepsOfTheSameTableAtOnceShareTheCases) {
  const fs::path ref = reference_table();
  const fs::path d = scratch("concurrent");
  const std::string bin = std::string(DRILLSIM_BINARY_DIR) + "/drillsim";
  pid_t pids[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::vector<std::string> args = {bin, "run", kScene, "--quiet", "--no-plots", "--threads", "1",
                                           "--out", (d / ("out" + std::to_string(k))).string(),
                                           "--set", "output=" + (d / "t.h5").string(),
                                           "--set", "work_dir=" + (d / "runs").string()};
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ASSERT_EQ(posix_spawn(&pids[k], bin.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  }
  std::size_t ran = 0;
  for (int k = 0; k < 2; ++k) {
    int status = 0;
    waitpid(pids[k], &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "run " << k << " status " << status;
    std::ifstream in(d / ("out" + std::to_string(k)) / "summary.json");
    const auto s = nlohmann::json::parse(in);
    EXPECT_EQ(s.at("status").get<std::string>(), "done") << s.dump();
    if (s.value("reused", false)) continue;  // started after the other had finished
    ran += s.at("runs_ran_by_this_process").get<std::size_t>();
  }
  EXPECT_EQ(ran, 4u) << "every case cut once, none twice";
  expect_same_table(ref, d / "t.h5");
  EXPECT_FALSE(fs::exists(d / "runs")) << "the last one out removes the run folder";
}

TEST(TableScene, TwoMpiProcessesGiveTheSameTableAsOne) {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun not installed";
  const fs::path ref = reference_table();
  const fs::path d = scratch("mpi");
  const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
                          "mpirun -n 2 " + std::string(DRILLSIM_BINARY_DIR) + "/drillsim run " + kScene +
                          sets(d, " --threads 1") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(summary_of(d).at("processes").get<int>(), 2);
  expect_same_table(ref, d / "t.h5");
}

TEST(TableScene, FailedCaseIsRecordedAndTheSweepGoesOn) {
  // At 5 MN/m the cutter goes through the 20 mm specimen (in 1.2 ms): that case fails, the other is
  // made. Far from the threshold: at 1.5 MN/m the cut holds at 4.5 mm, at 2 MN/m it reaches the
  // bottom after 4.5 ms of its 7.5 ms (seed 3 of today's genesis), so a force near those would
  // depend on the specimen.
  const fs::path d = scratch("failed");
  const auto r = run_drillsim("run " + kScene + sets(d, " --set grid.force=[0.2MN/m,5MN/m] --set grid.bhp=[0]"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const SurrogateTable t = SurrogateTable::read(d / "t.h5");
  EXPECT_EQ(t.cases_failed(), 1u);
  EXPECT_TRUE(t.is_missing(1));
  EXPECT_FALSE(t.is_missing(0));
  EXPECT_NE(t.case_info(1).failure_reason.find("bottom"), std::string::npos) << t.case_info(1).failure_reason;
  EXPECT_EQ(summary_of(d).at("cases_failed").get<int>(), 1);
  const auto warnings = summary_of(d).at("warnings");  // said in the summary too, not only printed
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].get<std::string>().find("1 grid point(s) of the table failed"), std::string::npos) << warnings;
}

// The shipped table is what its scene makes: its stored recipe hash is the hash the scene computes
// from today's code and inputs. When this fails, a change of the cut, the material or the grid has
// made the shipped table stale: remake it with `drillsim run configs/scenes/table_carthage.yaml`.
TEST(ShippedTable, HoldsTheRecipeOfItsScene) {
  const std::string scene = std::string(DRILLSIM_SOURCE_DIR) + "/configs/scenes/table_carthage.yaml";
  const auto r = run_drillsim("validate " + scene);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const SurrogateTable t = SurrogateTable::read(std::string(DRILLSIM_SOURCE_DIR) + "/tables/carthage_coarse.h5");
  EXPECT_NE(r.output.find("(recipe " + t.recipe_hash + ")"), std::string::npos)
      << "the shipped table holds recipe " << t.recipe_hash << "; the scene says: " << r.output;
  EXPECT_EQ(t.cases_failed(), 0u) << "the shipped table has failed cases";
}

// The shipped tables made from scratches (decisions 103, 106, 107, 115, 119: R_min 1 mm, 1.5-6 mm; R_min 0.5 mm,
// 0.5-3 mm, with the loose debris kept, flushed and capped at the side-flow height; R_min 0.35 mm, capped, 30 MPa;
// the rock whose broken bonds keep their faces, and the one whose debris resists rolling, capped, 30 MPa:
// decision 124): each is what its scene makes, and keeps the scratches it was inverted from; every value
// it holds that no scratch brackets says so.
struct ShippedScratch {
  const char* scene;
  const char* table;
  std::size_t depths;
  friend void PrintTo(const ShippedScratch& s, std::ostream* os) { *os << s.table; }
};

class ShippedScratchTable : public ::testing::TestWithParam<ShippedScratch> {};

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedScratchTable,
                         ::testing::Values(ShippedScratch{"table_carthage_scratch.yaml", "carthage_scratch.h5", 3},
                                           ShippedScratch{"table_carthage_scratch_fine.yaml",
                                                          "carthage_scratch_fine.h5", 4},
                                           ShippedScratch{"table_carthage_scratch_fine_flushed.yaml",
                                                          "carthage_scratch_fine_flushed.h5", 4},
                                           ShippedScratch{"table_carthage_scratch_fine_side_flow.yaml",
                                                          "carthage_scratch_fine_side_flow.h5", 4},
                                           ShippedScratch{"table_carthage_scratch_fine_side_flow_r035.yaml",
                                                          "carthage_scratch_fine_side_flow_r035.h5", 4},
                                           ShippedScratch{"table_carthage_scratch_fine_side_flow_faces.yaml",
                                                          "carthage_scratch_fine_side_flow_faces.h5", 4},
                                           ShippedScratch{"table_carthage_scratch_fine_side_flow_rolling.yaml",
                                                          "carthage_scratch_fine_side_flow_rolling.h5", 4}),
                         [](const auto& info) {
                           const std::string table = info.param.table;
                           return std::string(info.param.depths == 3                          ? "Rmin1mm"
                                              : table.find("r035") != std::string::npos      ? "Rmin035mmSideFlow30MPa"
                                              : table.find("faces") != std::string::npos     ? "BrokenBondFacesSideFlow30MPa"
                                              : table.find("rolling") != std::string::npos   ? "RollingResistanceSideFlow30MPa"
                                              : table.find("flushed") != std::string::npos   ? "Rmin05mmFlushed"
                                              : table.find("side_flow") != std::string::npos ? "Rmin05mmSideFlow"
                                                                                              : "Rmin05mm");
                         });

TEST_P(ShippedScratchTable, HoldsTheRecipeOfItsSceneAndItsScratches) {
  const std::string scene = std::string(DRILLSIM_SOURCE_DIR) + "/configs/scenes/" + GetParam().scene;
  const auto r = run_drillsim("validate " + scene);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const SurrogateTable t = SurrogateTable::read(std::string(DRILLSIM_SOURCE_DIR) + "/tables/" + GetParam().table);
  EXPECT_NE(r.output.find("(recipe " + t.recipe_hash + ")"), std::string::npos)
      << "the shipped table holds recipe " << t.recipe_hash << "; the scene says: " << r.output;
  EXPECT_EQ(t.cases_failed(), 0u);
  ASSERT_TRUE(t.scratch_source.has_value());
  EXPECT_EQ(t.scratch_source->depth_m.size(), GetParam().depths);
  // Depth does not fall as the force rises along any column (the inversion is monotone by construction).
  const std::size_t nF = t.axis(drillsim::table_axis::force).size(), columns = t.case_count() / nF;
  for (std::size_t c = 0; c < columns; ++c)
    for (std::size_t j = 1; j < nF; ++j)
      EXPECT_GE(t.values(j * columns + c).cut_depth_m, t.values((j - 1) * columns + c).cut_depth_m) << c << " " << j;
  // A value below the column's shallowest scratch thrust or above its deepest's carries a note.
  for (std::size_t c = 0; c < columns; ++c) {
    const double lo = t.scratch_source->knot_thrust_min_N_per_m[c], hi = t.scratch_source->knot_thrust_max_N_per_m[c];
    for (std::size_t j = 0; j < nF; ++j) {
      const double f = t.axis(drillsim::table_axis::force).values[j];
      if (f < lo || f > hi) {
        EXPECT_FALSE(t.case_info(j * columns + c).note.empty()) << c << " " << j;
      }
    }
  }
}

// Re-inverting a shipped scratch table from the scratches it keeps gives it back bit for bit under its own
// rule; under the other rule only the cases below the shallowest scratch change (decision 104).
TEST_P(ShippedScratchTable, ReinvertedFromItsScratchesUnderItsRuleIsItselfAndTheOtherRuleMovesOnlyTheNotedLowEnd) {
  const SurrogateTable t = SurrogateTable::read(std::string(DRILLSIM_SOURCE_DIR) + "/tables/" + GetParam().table);
  ASSERT_TRUE(t.scratch_source.has_value());
  ASSERT_EQ(t.scratch_source->below_shallowest_rule, "extend");
  const SurrogateTable same = drillsim::with_below_shallowest_rule(t, drillsim::BelowShallowest::extend);
  const SurrogateTable other = drillsim::with_below_shallowest_rule(t, drillsim::BelowShallowest::origin);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < t.case_count(); ++i) {
    EXPECT_EQ(same.values(i).cut_depth_m, t.values(i).cut_depth_m) << i;
    EXPECT_EQ(same.values(i).horizontal_force_N_per_m, t.values(i).horizontal_force_N_per_m) << i;
    EXPECT_EQ(same.case_info(i).note, t.case_info(i).note) << i;
    if (other.values(i).cut_depth_m != t.values(i).cut_depth_m) {
      ++moved;
      EXPECT_NE(t.case_info(i).note.find("below the shallowest scratch"), std::string::npos) << i;
    }
  }
  EXPECT_GT(moved, 0u);
  EXPECT_NE(other.recipe_hash, t.recipe_hash);
}

// A table scene whose scratches are already in its table file but whose force axis (or rule below
// the shallowest scratch) differs is re-inverted from them: no DEM run, and the table a sweep would
// give (decision 108). Here: the shipped fine table at 2n − 1 log forces instead of its n — every other
// force is one of the n, and reads the same — then under the other rule.
TEST(TableScene, ANewForceAxisOrRuleIsReinvertedFromTheScratchesTheTableKeepsWithoutADemRun) {
  const fs::path d = scratch("reinvert");
  const fs::path file = d / "t.h5";
  fs::copy_file(std::string(DRILLSIM_SOURCE_DIR) + "/tables/carthage_scratch_fine.h5", file);
  const SurrogateTable before = SurrogateTable::read(file);
  const std::size_t n = before.axis(drillsim::table_axis::force).size(), finer = 2 * n - 1;
  ASSERT_GE(n, 2u);
  const std::string scene = std::string(DRILLSIM_SOURCE_DIR) + "/configs/scenes/table_carthage_scratch_fine.yaml";
  const std::string base = " --quiet --no-plots --set output=" + file.string();
  const std::string axis =
      " --set 'grid.force={from: 0.02 MN/m, to: 1 MN/m, points: " + std::to_string(finer) + ", spacing: log}'";
  const auto r = run_drillsim("run " + scene + base + " --out " + (d / "out").string() + axis);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary_of(d);
  EXPECT_TRUE(s.at("reinverted").get<bool>());
  EXPECT_EQ(s.at("runs_ran").get<int>(), 0);
  const SurrogateTable after = SurrogateTable::read(file);
  EXPECT_EQ(after.recipe_hash, s.at("recipe_hash").get<std::string>());  // the scene's own recipe: reused next time
  ASSERT_EQ(after.axis(drillsim::table_axis::force).size(), finer);
  const std::size_t columns = before.case_count() / n;
  ASSERT_EQ(after.case_count(), finer * columns);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t c = 0; c < columns; ++c) {
      const auto& a = before.values(j * columns + c);
      const auto& b = after.values(2 * j * columns + c);
      EXPECT_NEAR(b.cut_depth_m, a.cut_depth_m, 1e-12 * (1 + std::abs(a.cut_depth_m))) << j << " " << c;
      EXPECT_NEAR(b.horizontal_force_N_per_m, a.horizontal_force_N_per_m, 1e-9 * a.horizontal_force_N_per_m);
      EXPECT_EQ(after.case_info(2 * j * columns + c).seeds, before.case_info(j * columns + c).seeds);
    }
  // Run again: now current, reused.
  const auto again = run_drillsim("run " + scene + base + " --out " + (d / "again" / "out").string() + axis);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(summary_of(d / "again").at("reused").get<bool>());
  // The other rule, on the original axis: only cases below the shallowest scratch move.
  const auto o = run_drillsim("run " + scene + base + " --out " + (d / "origin" / "out").string() +
                              " --set 'inversion={below_shallowest: origin}'");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_TRUE(summary_of(d / "origin").at("reinverted").get<bool>());
  const SurrogateTable origin = SurrogateTable::read(file);
  ASSERT_EQ(origin.case_count(), before.case_count());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < before.case_count(); ++i)
    if (origin.values(i).cut_depth_m != before.values(i).cut_depth_m) {
      ++moved;
      EXPECT_NE(before.case_info(i).note.find("below the shallowest scratch"), std::string::npos) << i;
    }
  EXPECT_GT(moved, 0u);
}
