// Genesis reaches its porosity, installs its isotropic stress, leaves no floaters, and a stored
// specimen is found again by its recipe.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "core/hash.hpp"
#include "cutter_dem/genesis/genesis.hpp"

using namespace drillsim::dem;

namespace {
GenesisRecipe small_recipe() {
  GenesisRecipe r;
  r.width = 0.02;
  r.height = 0.03;
  r.radius_min = 1.0e-3;
  r.isotropic_stress = 1e6;
  r.seed = 4;
  return r;
}
}  // namespace

TEST(Genesis, GrowsToTargetPorosityInstallsStressAndLeavesNoFloaters) {
  const GenesisRecipe r = small_recipe();
  const Specimen s = make_specimen(r);
  ASSERT_GT(s.size(), 50u);
  // The grown packing has porosity 0.16 by construction; the isotropic-stress step scales radii
  // (here by ~2%) and removing floaters opens their room; in a box only ~12 grains across the
  // walls add porosity too. Stated band: [0.15, 0.28].
  EXPECT_GT(s.porosity, 0.15);
  EXPECT_LT(s.porosity, 0.28);
  EXPECT_NEAR(s.isotropic_stress / r.isotropic_stress, 1.0, r.isotropic_tolerance);
  // every grain has at least 3 contacts: touching grains, or the box walls
  std::vector<int> degree(s.size(), 0);
  for (std::size_t b = 0; b < s.touch_a.size(); ++b) { ++degree[s.touch_a[b]]; ++degree[s.touch_b[b]]; }
  for (std::size_t k = 0; k < s.size(); ++k) {
    const int walls = (s.x[k] - s.radius[k] < 0) + (s.x[k] + s.radius[k] > r.width) + (s.y[k] - s.radius[k] < 0) +
                      (s.y[k] + s.radius[k] > r.height);
    EXPECT_GE(degree[k] + walls, 3) << "grain " << k;
  }
  // radii stay in the distribution (scaled by the isotropic step by at most a few %)
  for (double rad : s.radius) {
    EXPECT_GT(rad, 0.95 * r.radius_min);
    EXPECT_LT(rad, 1.05 * r.radius_min * r.radius_ratio);
  }
}

TEST(Genesis, SameRecipeGivesSameSpecimenAndCacheReusesIt) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "drillsim_genesis_test_cache";
  fs::remove_all(dir);
  setenv("DRILLSIM_CACHE_DIR", dir.c_str(), 1);
  GenesisRecipe r = small_recipe();
  r.seed = 5;
  bool reused = true;
  fs::path file;
  const Specimen a = cached_specimen(r, &reused, &file);
  EXPECT_FALSE(reused);
  EXPECT_TRUE(fs::exists(file));
  EXPECT_EQ(file.stem().string(), drillsim::recipe_hash(r.text()));
  const Specimen b = cached_specimen(r, &reused);
  EXPECT_TRUE(reused);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.touch_a, b.touch_a);
  r.porosity = 0.17;  // another recipe: another file
  EXPECT_NE(drillsim::recipe_hash(r.text()), file.stem().string());
  fs::remove_all(dir);
}
