// Config reading: values with units, defaults, bounds, unknown keys, includes and --set overrides,
// each error naming the file, the line and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config.hpp"
#include "core/error.hpp"
#include "../test_dir.hpp"

using drillsim::Bounds;
using drillsim::Config;
using drillsim::InputError;
using drillsim::Quantity;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, ReadsQuantitiesAndDefaults) {
  const Config c = Config::parse("density: 2620 kg/m3\nfriction: 0.5\n", "mat.yaml");
  EXPECT_DOUBLE_EQ(c.quantity("density", Quantity::Density), 2620.0);
  EXPECT_DOUBLE_EQ(c.number("friction", 0.3, Bounds::non_negative()), 0.5);
  EXPECT_DOUBLE_EQ(c.quantity("radius_min", Quantity::Length, 1.4e-3), 1.4e-3);
  EXPECT_NO_THROW(c.finish());
}

TEST(Config, UnknownKeyNamesFileLineAndKeyWithSuggestion) {
  const Config c = Config::parse("density: 2620\nfrction: 0.5\n", "mat.yaml");
  c.quantity("density", Quantity::Density);
  c.number("friction", 0.5);
  const std::string msg = error_of([&] { c.finish(); });
  EXPECT_NE(msg.find("mat.yaml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'frction'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'friction'"), std::string::npos) << msg;
}

TEST(Config, WrongUnitAndBoundsAreErrorsWithLine) {
  const Config c = Config::parse("a: 1\nstiffness: -3 GPa\nlength: 3 MPa\n", "s.yaml");
  std::string msg = error_of([&] { c.quantity("stiffness", Quantity::Pressure, std::nullopt, Bounds::positive()); });
  EXPECT_NE(msg.find("s.yaml:2: key 'stiffness'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must be > 0"), std::string::npos) << msg;
  msg = error_of([&] { c.quantity("length", Quantity::Length); });
  EXPECT_NE(msg.find("s.yaml:3: key 'length'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a length"), std::string::npos) << msg;
  msg = error_of([&] { c.quantity("missing", Quantity::Length); });
  EXPECT_NE(msg.find("key 'missing': missing"), std::string::npos) << msg;
}

TEST(Config, NestedKeysReportDottedPaths) {
  const Config c = Config::parse("cutter:\n  back_rake: 20 deg\n  height: ten\n", "cut.yaml");
  const Config cutter = c.child("cutter");
  EXPECT_NEAR(cutter.quantity("back_rake", Quantity::Angle), 0.349066, 1e-6);
  const std::string msg = error_of([&] { cutter.quantity("height", Quantity::Length); });
  EXPECT_NE(msg.find("cut.yaml:3: key 'cutter.height'"), std::string::npos) << msg;
}

TEST(Config, OverridesReachIncludedFilesAndAreNamedAsCommandLine) {
  namespace fs = std::filesystem;
  const fs::path dir = drillsim::testing::process_path("drillsim_config_test");
  fs::create_directories(dir / "materials");
  std::ofstream(dir / "materials" / "rock.yaml") << "density: 2620 kg/m3\nstrength: 91 MPa\n";
  std::ofstream(dir / "scene.yaml") << "scene: ucs\nmaterial: materials/rock.yaml\n";
  const Config c = Config::load(dir / "scene.yaml", {"material.strength=50 MPa", "material.bogus=1"});
  EXPECT_EQ(c.string("scene"), "ucs");
  const Config m = c.child_or_include("material");
  EXPECT_DOUBLE_EQ(m.quantity("strength", Quantity::Pressure), 50e6);
  EXPECT_DOUBLE_EQ(m.quantity("density", Quantity::Density), 2620.0);
  const std::string msg = error_of([&] { c.finish(); });
  EXPECT_NE(msg.find("command line --set material.bogus: unknown key"), std::string::npos) << msg;
  const std::string resolved = c.resolved_yaml();
  EXPECT_NE(resolved.find("strength: 50 MPa"), std::string::npos) << resolved;
  fs::remove_all(dir);
}

TEST(Config, OverrideOfAKeyNoMapHoldsIsReported) {
  const Config c = Config::parse("scene: ucs\n", "s.yaml", {"nowhere.deep.key=3"});
  c.string("scene");
  const std::string msg = error_of([&] { c.finish(); });
  EXPECT_NE(msg.find("--set nowhere.deep.key: no such key"), std::string::npos) << msg;
}

TEST(Config, ANullOverrideRemovesTheKeySoTheSceneReadsItAsNotSet) {
  const Config c = Config::parse("a: 1\nb:\n  c: 2\n  d: 3\n", "s.yaml", {"b.c=null", "a=~", "b.e=null"});
  EXPECT_FALSE(c.has("a"));
  EXPECT_DOUBLE_EQ(c.number("a", 5.0), 5.0);
  const Config b = c.child("b");
  EXPECT_FALSE(b.has("c"));
  EXPECT_DOUBLE_EQ(b.number("c", 7.0), 7.0);
  EXPECT_DOUBLE_EQ(b.number("d", 0.0), 3.0);
  EXPECT_NO_THROW(c.finish());  // nothing left unread, and a null override of an absent key is no error
  const std::string resolved = c.resolved_yaml();
  EXPECT_EQ(resolved.find("c: 2"), std::string::npos) << resolved;
}

TEST(Config, ListsOfQuantitiesAndMaps) {
  const Config c = Config::parse("wob: [10 kN, 20 kN, 30000]\nsections:\n  - {length: 10 m}\n  - {length: 2 ft}\n",
                                 "l.yaml");
  const auto w = c.quantity_list("wob", Quantity::Force);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_DOUBLE_EQ(w[2], 30000.0);
  const auto s = c.map_list("sections");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[1].quantity("length", Quantity::Length), 0.6096, 1e-12);
  const std::string msg = error_of([&] { s[0].quantity("mass", Quantity::Mass); });
  EXPECT_NE(msg.find("key 'sections[0].mass'"), std::string::npos) << msg;
}

TEST(Config, ChoiceOutsideAllowedIsRefused) {
  const Config c = Config::parse("mode: fast\n", "m.yaml");
  const std::string msg = error_of([&] { c.string("mode", std::nullopt, {"coarse", "default", "fine"}); });
  EXPECT_NE(msg.find("'fast' is not one of: coarse, default, fine"), std::string::npos) << msg;
}
