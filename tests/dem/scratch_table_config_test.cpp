// A table scene made from scratches (`grid.depth`, decision 102): its keys are read into a sweep of
// depth-controlled runs, bad ones are refused naming the key before any work, and the recipe says
// how the table was made while a new force axis keeps the runs' key (the scratches are re-inverted,
// not rerun).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "cutter_dem/sweep/table_sweep.hpp"
#include "cutter_dem/sweep/table_sweep_config.hpp"

using namespace drillsim;
namespace {

const std::string kScene = std::string(DRILLSIM_SOURCE_DIR) + "/tests/app/data/table_tiny.yaml";
// The tiny table as scratches: the base cut's loading without a force, two depths.
const std::vector<std::string> kScratch = {"cut.loading={speed: 2 m/s}", "grid.depth=[1.5 mm, 3 mm]"};

dem::TableSweepSetup read_with(std::vector<std::string> sets) {
  const Config c = Config::load(kScene, sets);
  c.touch("scene");
  dem::TableSweepSetup s = dem::read_table_sweep(c);
  c.finish();
  return s;
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string error_of(const std::vector<std::string>& sets) {
  try {
    read_with(sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ScratchTableConfig, GridDepthMakesARunPerDepthAndTheForceAxisTheTables) {
  const dem::TableSweepSetup s = read_with(kScratch);
  EXPECT_TRUE(s.from_scratches);
  ASSERT_EQ(s.plan.axes.size(), 3u);
  EXPECT_EQ(s.plan.axes[0].name, dem::scratch_depth_axis);
  EXPECT_EQ(s.plan.axes[0].values, (std::vector<double>{1.5e-3, 3e-3}));
  EXPECT_EQ(s.forces, (std::vector<double>{0.2e6, 0.4e6}));
  EXPECT_EQ(s.base.control, dem::cutting::CutControl::Depth);
  EXPECT_NE(dem::table_recipe(s).find("made from scratches"), std::string::npos);
}

TEST(ScratchTableConfig, ANewForceAxisChangesTheTableButNotTheRunsKey) {
  const dem::TableSweepSetup a = read_with(kScratch);
  const dem::TableSweepSetup b = read_with(plus(kScratch, {"grid.force=[0.1 MN/m, 0.2 MN/m, 0.4 MN/m]"}));
  EXPECT_NE(recipe_hash(dem::table_recipe(a)), recipe_hash(dem::table_recipe(b)));
  EXPECT_EQ(recipe_hash(dem::table_runs_recipe(a)), recipe_hash(dem::table_runs_recipe(b)));
  // A new depth changes both.
  const dem::TableSweepSetup c = read_with(plus(kScratch, {"grid.depth=[1.5 mm, 4 mm]"}));
  EXPECT_NE(recipe_hash(dem::table_runs_recipe(a)), recipe_hash(dem::table_runs_recipe(c)));
  // A table of force-controlled cuts keeps its recipe as it was: runs' recipe = table's recipe.
  const dem::TableSweepSetup f = read_with({});
  EXPECT_EQ(dem::table_recipe(f), dem::table_runs_recipe(f));
  EXPECT_EQ(dem::table_recipe(f).find("scratches"), std::string::npos);
}

TEST(ScratchTableConfig, ADepthOrForceInTheBaseCutIsRefusedNamingTheKey) {
  const std::string e = error_of({"cut.loading={speed: 2 m/s, depth: 2 mm}", "grid.depth=[1.5 mm, 3 mm]"});
  EXPECT_NE(e.find("loading.depth"), std::string::npos) << e;
  EXPECT_NE(e.find("grid.depth"), std::string::npos) << e;
  const std::string f = error_of({"grid.depth=[1.5 mm, 3 mm]"});  // the tiny table's loading.force
  EXPECT_NE(f.find("loading.force"), std::string::npos) << f;
}

TEST(ScratchTableConfig, ADepthTheSpecimenCannotTakeIsRefusedNamingGridDepth) {
  const std::string e = error_of(plus(kScratch, {"grid.depth=[1.5 mm, 30 mm]"}));
  EXPECT_NE(e.find("grid.depth"), std::string::npos) << e;
  EXPECT_NE(e.find("d = 0.03 m"), std::string::npos) << e;
  const std::string n = error_of(plus(kScratch, {"grid.depth=[-1 mm, 3 mm]"}));
  EXPECT_NE(n.find("depth"), std::string::npos) << n;
}

TEST(ScratchTableConfig, TheRuleBelowTheShallowestScratchIsReadAndIsPartOfTheTablesRecipeNotTheRuns) {
  const dem::TableSweepSetup a = read_with(kScratch);
  EXPECT_EQ(a.below_shallowest, BelowShallowest::extend);  // the default (decision 104)
  const dem::TableSweepSetup o = read_with(plus(kScratch, {"inversion={below_shallowest: origin}"}));
  EXPECT_EQ(o.below_shallowest, BelowShallowest::origin);
  EXPECT_NE(recipe_hash(dem::table_recipe(a)), recipe_hash(dem::table_recipe(o)));
  EXPECT_EQ(recipe_hash(dem::table_runs_recipe(a)), recipe_hash(dem::table_runs_recipe(o)));
  const std::string bad = error_of(plus(kScratch, {"inversion={below_shallowest: cubic}"}));
  EXPECT_NE(bad.find("below_shallowest"), std::string::npos) << bad;
  const std::string not_scratch = error_of({"inversion={below_shallowest: origin}"});
  EXPECT_NE(not_scratch.find("inversion"), std::string::npos) << not_scratch;
}

// A scratch table's force axis costs no DEM run, so its point count may be a preset (decision 114):
// coarse 9, default 33, fine 129 log points, the same axis as the number; a cut table, where each
// force is a run, takes a number and says why a preset name is refused.
TEST(ScratchTableConfig, TheForceAxisPointsMayBeAPresetOnAScratchTableOnly) {
  for (const auto& [name, n] : {std::pair{"coarse", 9u}, std::pair{"default", 33u}, std::pair{"fine", 129u}}) {
    const auto preset = read_with(plus(kScratch, {std::string("grid.force={from: 0.02 MN/m, to: 1 MN/m, points: ") +
                                                  name + ", spacing: log}"}));
    const auto number = read_with(plus(kScratch, {"grid.force={from: 0.02 MN/m, to: 1 MN/m, points: " +
                                                  std::to_string(n) + ", spacing: log}"}));
    ASSERT_EQ(preset.forces.size(), n) << name;
    EXPECT_EQ(preset.forces, number.forces) << name;
  }
  const std::string why = error_of({"grid.force={from: 0.2 MN/m, to: 0.4 MN/m, points: default, spacing: log}"});
  EXPECT_NE(why.find("grid.force.points"), std::string::npos) << why;
  EXPECT_NE(why.find("made from scratches"), std::string::npos) << why;
  EXPECT_NE(error_of(plus(kScratch, {"grid.force={from: 0.02 MN/m, to: 1 MN/m, points: medium, spacing: log}"}))
                .find("points"),
            std::string::npos);
}
