#pragma once
// Making (or reusing) a surrogate table: the work of `scene: table`, shared with the scenes that
// may build the table they need when it is missing (`bit: {table_scene: ...}` in a drill scene).
//
// A table file whose recipe hash equals the sweep's is reused and nothing is recomputed. Otherwise
// the unfinished runs are run (resumable; shared among MPI processes, other drillsim processes that
// need the same table at the same time, and local cores), the table is assembled and written
// atomically by process 0, and the runs' folder is removed by the last process that used it.
#include <cstddef>
#include <filesystem>
#include <string>

#include "app/scene.hpp"
#include "cutter_dem/sweep/table_sweep.hpp"

namespace drillsim::app {

/// A table sweep read from a scene, with its recipe and hash.
struct TablePlan {
  dem::TableSweepSetup sweep;
  std::string recipe, hash;
  // Key of the sweep's finished runs (their folder and manifest): the recipe's hash with the DEM's
  // code version, so runs made by other code are never resumed from (docs/decisions.md, decision 20).
  std::string run_key;
  explicit TablePlan(dem::TableSweepSetup s);
  /// True when `sweep.output` exists and holds this recipe.
  bool table_is_current() const;
};

/// What making the table took.
struct TableOutcome {
  bool reused = false;                 // the file already held the recipe
  bool reinverted = false;             // the file's scratches re-inverted at a new force axis or rule (no DEM run)
  std::size_t runs_ran = 0;            // by all processes
  std::size_t runs_ran_here = 0;       // by this process (process 0 with MPI)
  std::size_t runs_resumed = 0;        // finished before this start (a resumed sweep)
  std::size_t cases_failed = 0;
  double sweep_wall_seconds = 0;       // s, from the first run to the last process's end
  double runs_cpu_seconds = 0;         // s, the runs' own wall times added up
  double particle_steps_per_second = 0;  // mean over the runs that finished
};

/// The recipe hash stored in a table file; "" when there is none or the file is unreadable.
std::string table_file_hash(const std::filesystem::path& file);

/// Reuses or makes the table `plan.sweep.output`. Every process calls it; only process 0 writes. A table
/// made from the same scratches with another force axis or rule is re-inverted from them instead of
/// swept again (decision 108).
TableOutcome make_table(const TablePlan& plan, const RunContext& ctx);

}  // namespace drillsim::app
