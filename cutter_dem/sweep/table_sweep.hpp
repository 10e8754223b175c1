#pragma once
// A surrogate table made by sweeping the single-cutter DEM over (F, V, BHP): the base cut, the
// grid, the realisations, where the table goes. See docs/surrogate_table.md ("Making a table").
#include <filesystem>
#include <string>
#include <vector>

#include "cutter_dem/cutting/cut_setup.hpp"
#include "cutter_dem/sweep/run_record.hpp"
#include "core/scratch_inversion.hpp"
#include "cutter_dem/sweep/sweep_plan.hpp"

namespace drillsim::dem {

struct TableSweepSetup {
  cutting::CutSetup base;            // every knob of the cut except F, V, P and the seed
  SweepPlan plan;                    // axes force_N_per_m, speed_m_per_s, bhp_Pa; realisations; seed
  // A table made from scratches (`grid.depth`, decision 102): the runs are scratches (the base cut
  // is depth-controlled) at the plan's first axis, `depth_m`; the table's force axis is `forces`,
  // each column's depth and F_h at a thrust by the monotone inversion of scratch_inversion.hpp.
  bool from_scratches = false;
  std::vector<double> forces;        // N/m, the table's force axis (from_scratches only)
  BelowShallowest below_shallowest = BelowShallowest::extend;  // the rule below the shallowest scratch (decision 104)
  std::filesystem::path output;      // the table file
  std::filesystem::path work_dir;    // finished runs (resume); empty: next to the output
};

/// The recipe: the base cut's canonical text (cut_recipe), the grid and the seeds. Its hash names
/// the table; any change of any input changes it, and nothing else does.
std::string table_recipe(const TableSweepSetup& s);
/// The part of the recipe the runs depend on: the recipe without a scratch table's force axis (the
/// inversion's grid), so that a new force axis re-inverts the stored scratches instead of rerunning
/// them. For a table of force-controlled cuts it is the recipe.
std::string table_runs_recipe(const TableSweepSetup& s);

/// The axis name of a scratch table's runs.
inline constexpr const char* scratch_depth_axis = "depth_m";

/// The folder holding the finished runs of this recipe (work_dir, or "<output>.runs-<hash>").
std::filesystem::path table_work_dir(const TableSweepSetup& s, const std::string& hash);

/// Makes (or finds in the cache) the specimen of every realisation, so that the runs sharing a
/// specimen do not all make it at once. Realisations are made in parallel on `threads` cores.
/// With adaptive seeds, only the first `min` (the later ones as a round needs them).
void prepare_table_specimens(const TableSweepSetup& s, int threads);
/// The same for the listed realisations.
void prepare_table_specimens(const TableSweepSetup& s, const std::vector<int>& realisations, int threads);

/// The simulated time of a run's cut, s, as a measure of its cost: the cut length over the speed,
/// or the duration, whichever stops it first (the settling time added). Used to start the slowest
/// runs first.
double expected_case_seconds(const TableSweepSetup& s, const SweepRun& run);

/// One run: the base cut at the run's (F, V, P) with constant profiles and the run's specimen seed,
/// single-threaded, no snapshots. Throws SimulationError when the cut fails.
RunRecord run_table_case(const cutting::CutSetup& base, const SweepRun& run);

}  // namespace drillsim::dem
