// scene: table — a surrogate table from a sweep of DEM cuts over (F, V, BHP).
// Reads the sweep (cutter_dem/sweep/table_sweep_config.hpp), reuses an existing table of the same
// recipe, runs the unfinished runs (resumable; shared among MPI processes and local cores) and
// assembles the table. Only process 0 assembles and writes.
#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "app/mpi_session.hpp"
#include "app/scenes/scene_factories.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/hdf5_io.hpp"
#include "core/progress.hpp"
#include "cutter_dem/sweep/sweep_runner.hpp"
#include "cutter_dem/sweep/table_assembly.hpp"
#include "cutter_dem/sweep/table_sweep_config.hpp"

namespace drillsim::app {
namespace {
namespace fs = std::filesystem;

/// The recipe hash of an existing table file, or "" when there is none or it is unreadable.
std::string existing_table_hash(const fs::path& file) {
  if (!fs::exists(file)) return "";
  try {
    const h5::Reader r(file);
    return r.has_attribute("/", "recipe_hash") ? r.attribute_string("/", "recipe_hash") : "";
  } catch (const std::exception&) {
    return "";
  }
}

class TableScene : public Scene {
 public:
  explicit TableScene(dem::TableSweepSetup s) : s_(std::move(s)), recipe_(dem::table_recipe(s_)), hash_(recipe_hash(recipe_)) {}

  std::string describe() const override {
    return fmt::format("table: {} grid points × {} realisation(s) = {} DEM cuts -> {} (recipe {})",
                       s_.plan.point_count(), s_.plan.realisations, s_.plan.run_count(), s_.output.string(), hash_);
  }

  void run(const RunContext& ctx, Summary& summary) override {
    summary.set("table_file", fs::absolute(s_.output).lexically_normal().string());
    summary.set("recipe_hash", hash_);
    summary.set("grid_points", s_.plan.point_count());
    summary.set("runs_total", s_.plan.run_count());
    if (existing_table_hash(s_.output) == hash_) {
      inform(fmt::format("table: {} already holds recipe {}; reused, nothing recomputed", s_.output.string(), hash_));
      const SurrogateTable t = SurrogateTable::read(s_.output);
      summary.set("reused", true);
      summary.set("runs_ran", 0);
      summary.set("cases_failed", t.cases_failed());
      return;
    }
    const fs::path work = dem::table_work_dir(s_, hash_);
    const dem::RunStore store(work, hash_, s_.plan.run_count());
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t finished_before = ctx.process == 0 ? store.finished_count() : 0;
    if (ctx.process == 0) dem::prepare_table_specimens(s_, ctx.threads);
    if (const MpiSession* mpi = MpiSession::current()) mpi->barrier();
    const dem::TableSweepSetup& setup = s_;
    dem::run_sweep(
        s_.plan, store, [&setup](const dem::SweepRun& r) { return dem::run_table_case(setup.base, r); },
        {ctx.process, ctx.process_count, ctx.threads});
    if (const MpiSession* mpi = MpiSession::current()) mpi->barrier();  // every process has finished its runs
    const double sweep_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (ctx.process != 0) return;
    summary.set("reused", false);
    summary.set("runs_ran", s_.plan.run_count() - finished_before);  // by all processes
    summary.set("runs_resumed", finished_before);
    summary.set("sweep_wall_seconds", sweep_s);

    SurrogateTable table = dem::assemble_table(s_.plan, store, recipe_);
    if (table.cases_missing() > table.cases_failed()) {
      throw SimulationError(fmt::format("table: {} of {} grid points have no finished runs in {} (a process stopped?)",
                                        table.cases_missing() - table.cases_failed(), table.case_count(), work.string()));
    }
    table.write(s_.output);
    double run_seconds = 0, pss = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < s_.plan.run_count(); ++i) {
      if (const auto rec = store.load(i)) {
        run_seconds += rec->wall_seconds;
        if (rec->ok && rec->particle_steps_per_second > 0) {
          pss += rec->particle_steps_per_second;
          ++n;
        }
      }
    }
    summary.set("cases_failed", table.cases_failed());
    summary.set("runs_cpu_seconds", run_seconds);
    summary.set("runs_per_hour",
                sweep_s > 0 ? 3600.0 * static_cast<double>(s_.plan.run_count() - finished_before) / sweep_s : 0.0);
    summary.set("particle_steps_per_second", n ? pss / static_cast<double>(n) : 0.0);
    // The runs are in the table now; their folder is only needed to resume an unfinished sweep.
    std::error_code ec;
    fs::remove_all(work, ec);
    if (table.cases_failed() > 0) {
      inform(fmt::format("table: {} grid point(s) failed; readers refuse or flag them (drillsim info {})",
                         table.cases_failed(), s_.output.string()), true);
    }
  }

 private:
  dem::TableSweepSetup s_;
  std::string recipe_, hash_;
};
}  // namespace

std::unique_ptr<Scene> make_table_scene(const Config& root) {
  return std::make_unique<TableScene>(dem::read_table_sweep(root));
}

}  // namespace drillsim::app
