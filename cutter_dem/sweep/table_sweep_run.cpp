#include "cutter_dem/sweep/table_sweep_run.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/surrogate_table.hpp"
#include "cutter_dem/sweep/run_store.hpp"
#include "cutter_dem/sweep/sweep_runner.hpp"
#include "cutter_dem/sweep/table_assembly.hpp"

namespace drillsim::dem {

TableSweepOutcome run_table_sweep(const TableSweepSetup& s, const std::string& recipe, const std::string& run_key,
                                  const std::function<bool()>& table_is_current, const SweepProcesses& procs) {
  const std::filesystem::path work = table_work_dir(s, run_key);
  // Every process that needs this table joins its run folder, with or without MPI (two drill scenes
  // missing the same table, two `run`s of one table scene): they share the runs, each waits for the
  // others' runs, and the last one out removes the folder (decision 27).
  std::optional<RunStore> store;
  store.emplace(work, run_key, s.plan.run_count());
  TableSweepOutcome out;
  if (procs.agree(table_is_current())) {  // another process finished it while this one joined
    store->remove_if_last();
    out.finished_elsewhere = true;
    return out;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t finished_before = procs.process == 0 ? store->finished_count() : 0;
  if (procs.process == 0) prepare_table_specimens(s, procs.threads);
  procs.barrier();
  SweepPartition part{procs.process, procs.process_count, procs.threads, {}};
  part.expected_cost = [&s](const SweepRun& r) { return expected_case_seconds(s, r); };
  // A later round's seeds (adaptive seeds) are made once each before the runs that share them start.
  part.before_round = [&s, &procs](const std::vector<const SweepRun*>& runs) {
    std::vector<int> seeds;
    for (const SweepRun* r : runs)
      if (r->realisation >= s.plan.adaptive.min &&
          std::find(seeds.begin(), seeds.end(), r->realisation) == seeds.end())
        seeds.push_back(r->realisation);
    if (s.plan.adaptive.on() && !seeds.empty()) prepare_table_specimens(s, seeds, procs.threads);
  };
  const SweepProgress here =
      run_sweep(s.plan, *store, [&s](const SweepRun& r) { return run_table_case(s.base, r); }, part);
  // Every run needed is stored now (with adaptive seeds, fewer than the plan's maximum).
  const std::size_t finished_after = store->finished_count();
  if (procs.process != 0) store.reset();  // done with the folder: process 0 may remove it
  procs.barrier();  // every process has finished its runs
  out.sweep_wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.runs_ran = finished_after - finished_before;
  out.runs_ran_here = here.ran;
  out.runs_resumed = finished_before;
  if (procs.process != 0) return out;

  SurrogateTable table = s.from_scratches ? assemble_scratch_table(s.plan, s.forces, s.below_shallowest, *store, recipe)
                                          : assemble_table(s.plan, *store, recipe);
  if (table.cases_missing() > table.cases_failed()) {
    throw SimulationError(fmt::format("table: {} of {} grid points have no finished runs in {} (a process stopped?)",
                                      table.cases_missing() - table.cases_failed(), table.case_count(), work.string()));
  }
  // Another process sharing the sweep may have written the same table already: it stands.
  if (!table_is_current()) table.write(s.output);
  double pss = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.plan.run_count(); ++i) {
    if (const auto rec = store->load(i)) {
      out.runs_cpu_seconds += rec->wall_seconds;
      if (rec->ok && rec->particle_steps_per_second > 0) {
        pss += rec->particle_steps_per_second;
        ++n;
      }
    }
  }
  out.cases_failed = table.cases_failed();
  out.particle_steps_per_second = n ? pss / static_cast<double>(n) : 0.0;
  // The runs are in the table now; their folder is only needed to resume an unfinished sweep, or
  // by another process still sharing it (which then removes it).
  store->remove_if_last();
  if (out.cases_failed > 0) {
    inform(fmt::format("table: {} grid point(s) failed; readers refuse or flag them (drillsim info {})",
                       out.cases_failed, s.output.string()), true);
  }
  return out;
}

}  // namespace drillsim::dem
