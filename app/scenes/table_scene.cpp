// scene: table — a surrogate table from a sweep of DEM cuts over (F, V, BHP).
// Reads the sweep (cutter_dem/sweep/table_sweep_config.hpp) and reuses or makes the table
// (app/coupling/table_maker.hpp; the drill scene makes a missing table the same way).
#include <filesystem>

#include <fmt/format.h>

#include "app/coupling/table_maker.hpp"
#include "app/scenes/scene_factories.hpp"
#include "core/surrogate_table.hpp"
#include "cutter_dem/sweep/seed_rule.hpp"
#include "cutter_dem/sweep/table_sweep_config.hpp"

namespace drillsim::app {
namespace {
namespace fs = std::filesystem;

class TableScene : public Scene {
 public:
  explicit TableScene(dem::TableSweepSetup s) : plan_(std::move(s)) {}

  std::string describe() const override {
    const auto& p = plan_.sweep.plan;
    if (p.adaptive.on())
      return fmt::format("table: {} grid points × {} to {} realisations (added until the standard error over seeds is "
                         "below {:g} of the mean) = {} to {} DEM cuts -> {} (recipe {})",
                         p.point_count(), p.adaptive.min, p.realisations, p.adaptive.relative_tolerance,
                         p.point_count() * static_cast<std::size_t>(p.adaptive.min), p.run_count(),
                         plan_.sweep.output.string(), plan_.hash);
    if (plan_.sweep.from_scratches)
      return fmt::format("table from scratches: {} scratch points (depth x speed x BHP) × {} realisation(s) = {} DEM "
                         "scratches, each (speed, BHP) column inverted at {} forces -> {} (recipe {})",
                         p.point_count(), p.realisations, p.run_count(), plan_.sweep.forces.size(),
                         plan_.sweep.output.string(), plan_.hash);
    return fmt::format("table: {} grid points × {} realisation(s) = {} DEM cuts -> {} (recipe {})", p.point_count(),
                       p.realisations, p.run_count(), plan_.sweep.output.string(), plan_.hash);
  }

  void run(const RunContext& ctx, Summary& summary) override {
    summary.set("table_file", fs::absolute(plan_.sweep.output).lexically_normal().string());
    summary.set("recipe_hash", plan_.hash);
    summary.set("grid_points", plan_.sweep.plan.point_count());
    summary.set("made_from", plan_.sweep.from_scratches ? "scratches" : "cuts");
    summary.set("runs_total", plan_.sweep.plan.run_count());
    const TableOutcome o = make_table(plan_, ctx);
    if (plan_.sweep.plan.adaptive.on() && fs::exists(plan_.sweep.output)) adaptive_seed_summary(summary);
    summary.set("reused", o.reused);
    summary.set("reinverted", o.reinverted);
    summary.set("runs_ran", o.runs_ran);
    summary.set("cases_failed", o.cases_failed);
    if (o.cases_failed > 0)  // the table stands, with holes its readers refuse or flag: said in `warnings` too
      summary.warn(fmt::format("{} grid point(s) of the table failed: its readers refuse or flag a look-up that needs "
                               "one; `drillsim info {}` lists them with the reason",
                               o.cases_failed, plan_.sweep.output.string()));
    if (o.reused || o.reinverted) return;
    summary.set("runs_resumed", o.runs_resumed);
    summary.set("runs_ran_by_this_process", o.runs_ran_here);
    summary.set("sweep_wall_seconds", o.sweep_wall_seconds);
    summary.set("runs_cpu_seconds", o.runs_cpu_seconds);
    summary.set("runs_per_hour", o.sweep_wall_seconds > 0 ? 3600.0 * static_cast<double>(o.runs_ran) / o.sweep_wall_seconds : 0.0);
    summary.set("particle_steps_per_second", o.particle_steps_per_second);
  }

 private:
  // What the adaptive seeds did, from the table's own records (a reused table says the same).
  void adaptive_seed_summary(Summary& summary) const {
    const SurrogateTable t = SurrogateTable::read(plan_.sweep.output);
    std::size_t seeds = 0, met = 0, at_max = 0;
    for (std::size_t i = 0; i < t.case_count(); ++i) {
      const TableCase& c = t.case_info(i);
      seeds += c.seeds.size();
      met += c.seed_stop == dem::seed_stop_name(dem::SeedStop::tolerance_met) ? 1 : 0;
      at_max += c.seed_stop == dem::seed_stop_name(dem::SeedStop::maximum_reached) ? 1 : 0;
    }
    summary.set("seeds_used", seeds);
    summary.set("points_tolerance_met", met);
    summary.set("points_ended_by_max_seeds", at_max);
  }

  TablePlan plan_;
};
}  // namespace

std::unique_ptr<Scene> make_table_scene(const Config& root) {
  return std::make_unique<TableScene>(dem::read_table_sweep(root));
}

}  // namespace drillsim::app
