#include "app/coupling/table_maker.hpp"

#include <optional>

#include <fmt/format.h>

#include "app/mpi_session.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/hdf5_io.hpp"
#include "core/progress.hpp"
#include "core/scratch_table.hpp"
#include "core/surrogate_table.hpp"
#include "cutter_dem/code_version.hpp"
#include "cutter_dem/sweep/table_sweep_run.hpp"

namespace drillsim::app {
namespace fs = std::filesystem;

TablePlan::TablePlan(dem::TableSweepSetup s)
    : sweep(std::move(s)),
      recipe(dem::table_recipe(sweep)),
      hash(recipe_hash(recipe)),
      run_key(recipe_hash(dem::table_runs_recipe(sweep) + "cut code " + std::string(dem::cut_code_version()) + "\n")) {}

bool TablePlan::table_is_current() const { return table_file_hash(sweep.output) == hash; }

std::string table_file_hash(const fs::path& file) {
  if (!fs::exists(file)) return "";
  try {
    const h5::Reader r(file);
    return r.has_attribute("/", "recipe_hash") ? r.attribute_string("/", "recipe_hash") : "";
  } catch (const std::exception&) {
    return "";
  }
}

namespace {
void barrier() {
  if (const MpiSession* mpi = MpiSession::current()) mpi->barrier();
}
// With MPI every process must take the same way: process 0's view, on all of them.
bool agreed(bool value) {
  const MpiSession* mpi = MpiSession::current();
  return mpi ? mpi->broadcast(value ? 1 : 0) != 0 : value;
}

TableOutcome reuse(const TablePlan& plan) {
  const dem::TableSweepSetup& s = plan.sweep;
  TableOutcome out;
  inform(fmt::format("table: {} already holds recipe {}; reused, nothing recomputed", s.output.string(), plan.hash));
  const SurrogateTable existing = SurrogateTable::read(s.output);
  // A table is a product of its inputs and is reused by them; the code that made it is said
  // (decision 20): a cache is keyed by the code, a shipped table is not remade by every edit.
  if (!existing.made_or_reproduced_by(dem::cut_code_version()))
    inform(fmt::format("table: {} was made by DEM code {} (this build: {}); remake it (delete it, run again) "
                       "where the code change affects cuts",
                       s.output.string(), existing.code_version.empty() ? "of unrecorded version" : existing.code_version,
                       dem::cut_code_version()), true);
  out.reused = true;
  out.cases_failed = existing.cases_failed();
  return out;
}
// A table made from the same scratches (the file's recipe is this sweep's runs recipe followed by
// another force axis or rule): re-inverting it gives what a new sweep would, with no DEM run
// (decision 108). Its scratches' means are in the file; their runs may long be gone.
std::optional<SurrogateTable> reinvertible_table(const TablePlan& plan) {
  const dem::TableSweepSetup& s = plan.sweep;
  if (!s.from_scratches || !fs::exists(s.output)) return std::nullopt;
  try {
    SurrogateTable t = SurrogateTable::read(s.output);
    const std::string runs = dem::table_runs_recipe(s);
    if (t.scratch_source && t.recipe.size() > runs.size() && t.recipe.compare(0, runs.size(), runs) == 0) return t;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

TableOutcome reinvert(const TablePlan& plan, const SurrogateTable& old, const RunContext& ctx) {
  const dem::TableSweepSetup& s = plan.sweep;
  SurrogateTable t = reinverted_at(old, s.forces, s.below_shallowest);
  t.recipe = plan.recipe;
  t.recipe_hash = plan.hash;
  if (ctx.process == 0) t.write(s.output);
  barrier();
  const std::size_t points = old.scratch_source->depth_m.size() * (old.case_count() / old.axes().front().size());
  inform(fmt::format("table: {} re-inverted from the {} scratch points (seeds averaged) it keeps at {} forces (rule "
                     "'{}'; recipe {} -> {}); no DEM run", s.output.string(), points, s.forces.size(),
                     to_string(s.below_shallowest), old.recipe_hash, plan.hash));
  TableOutcome out;
  out.reinverted = true;
  out.cases_failed = t.cases_failed();
  return out;
}
}  // namespace

TableOutcome make_table(const TablePlan& plan, const RunContext& ctx) {
  if (agreed(plan.table_is_current())) return reuse(plan);
  if (const std::optional<SurrogateTable> old = reinvertible_table(plan); agreed(old.has_value())) {
    if (old) return reinvert(plan, *old, ctx);
    throw SimulationError("table: process 0 re-inverts " + plan.sweep.output.string() + ", which this process cannot read");
  }
  // The sweep, with this run's processes: MPI's barrier and agreement, or a single process's.
  const dem::SweepProcesses processes{ctx.process, ctx.process_count, ctx.threads, barrier, agreed};
  const dem::TableSweepOutcome o = dem::run_table_sweep(
      plan.sweep, plan.recipe, plan.run_key, [&plan] { return plan.table_is_current(); }, processes);
  if (o.finished_elsewhere) return reuse(plan);
  TableOutcome out;
  out.runs_ran = o.runs_ran;
  out.runs_ran_here = o.runs_ran_here;
  out.runs_resumed = o.runs_resumed;
  out.cases_failed = o.cases_failed;
  out.sweep_wall_seconds = o.sweep_wall_seconds;
  out.runs_cpu_seconds = o.runs_cpu_seconds;
  out.particle_steps_per_second = o.particle_steps_per_second;
  return out;
}

}  // namespace drillsim::app
