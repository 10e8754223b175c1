// scene: synthetic_table — a surrogate table in the real format, filled from a stated cutter law
// instead of the DEM (core/synthetic_table.hpp). For tests and examples until DEM tables exist.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app/scenes/scene_factories.hpp"
#include "core/progress.hpp"
#include "core/synthetic_table_config.hpp"
#include "core/table_consistency.hpp"

namespace drillsim::app {
namespace {

class SyntheticTableScene : public Scene {
 public:
  SyntheticTableSpec spec;
  std::filesystem::path output;  // empty: <out>/table.h5

  std::string describe() const override {
    std::size_t n = 1;
    for (const auto& a : spec.axes) n *= a.size();
    return fmt::format("synthetic surrogate table '{}' ({} grid points) from its stated law", spec.name, n);
  }

  void run(const RunContext& ctx, Summary& summary) override {
    SurrogateTable t = make_synthetic_table(spec);
    const auto file = output.empty() ? ctx.out_dir / "table.h5" : output;
    t.write(file);
    inform(fmt::format("wrote {}", file.string()));
    summary.set("table_file", std::filesystem::absolute(file).lexically_normal().string());
    summary.set("cases", t.case_count());
    summary.set("cases_failed", t.cases_failed());
    summary.set("recipe_hash", t.recipe_hash);
    for (const auto& a : t.axes()) {
      summary.set(a.name + "_min", a.min());
      summary.set(a.name + "_max", a.max());
      summary.set(a.name + "_points", a.size());
    }
    const auto [lo, hi] = std::minmax_element(t.cut_depth().begin(), t.cut_depth().end());
    summary.set("cut_depth_min_m", *lo);
    summary.set("cut_depth_max_m", *hi);
    summary.set("consistency_violations", check_table_consistency(t).violations.size());
  }
};

}  // namespace

std::unique_ptr<Scene> make_synthetic_table_scene(const Config& root) {
  auto s = std::make_unique<SyntheticTableScene>();
  s->spec = read_synthetic_table_spec(root);
  if (root.has("output")) s->output = root.path("output", false);
  s->spec.law.validate();
  return s;
}

}  // namespace drillsim::app
