#pragma once
// Shared set-ups for the drillstring tests: the shipped scenes (one library of scenes for tests,
// benchmarks and users) and small programmatic strings.
#include <filesystem>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "drillstring/drill_setup.hpp"
#include "drillstring/drillstring_config.hpp"

namespace drill_test {
using namespace drillsim;
using namespace drillsim::drillstring;

inline std::filesystem::path scene_path(const std::string& name) {
  return std::filesystem::path(DRILLSIM_SOURCE_DIR) / "configs" / "scenes" / name;
}

struct LoadedScene {
  DrillSetup setup;
  BitSpec bit;
};

/// A shipped scene with `--set` style overrides.
inline LoadedScene load_scene(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const Config root = Config::load(scene_path(name), overrides);
  root.string("scene");
  LoadedScene s;
  s.setup = read_drill_setup(root);
  s.bit = read_bit_spec(root.child_or_empty("bit"), s.setup.string);
  root.finish();
  return s;
}

/// A uniform steel string of one section (plus a rigid bit of the same diameter, 1 kg).
inline StringDefinition uniform_string(double length, double od, double id, int elements) {
  StringDefinition d;
  d.name = "uniform";
  Section s;
  s.kind = SectionKind::Collar;
  s.name = "uniform collar";
  s.length = length;
  s.outer_diameter = od;
  s.inner_diameter = id;
  s.elements = elements;
  d.sections.push_back(s);
  return d;
}
}  // namespace drill_test
