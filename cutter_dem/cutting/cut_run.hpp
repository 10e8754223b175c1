#pragma once
// Runs one cut (design: cutter_dem.md, "Cutting"). Writes nothing (the scene writes the outputs);
// holds no global state, so several runs may go on in several threads at once. Throws
// SimulationError when the run diverges or the cutter reaches the bottom or the end of the specimen.
#include <functional>
#include <string>

#include "cutter_dem/benchmark/memory_use.hpp"
#include "cutter_dem/cutting/cut_result.hpp"
#include "cutter_dem/cutting/cut_setup.hpp"
#include "cutter_dem/genesis/genesis_recipe.hpp"
#include "cutter_dem/genesis/specimen.hpp"

namespace drillsim::dem::cutting {

struct CutRunOptions {
  /// Called now and then from the running thread with the fraction done and a note (may be empty).
  std::function<void(double, const std::string&)> progress;
  /// When given, a run that fails (SimulationError) leaves here what it had done so far (series,
  /// figures over it, cracks, snapshots; stop_reason "failed: ...") before the error is rethrown.
  CutResult* partial = nullptr;
  /// The process's memory just before the specimen was built (the caller's mark, e.g. the cut scene's); when
  /// not taken, run_cut takes it: before the specimen when it builds one, else at its start. The result
  /// keeps it (CutResult::memory_at_start) for the summary's memory above the start (decision 97).
  MemoryMark memory_at_start;
};

/// The cut on the cached genesis specimen of `s` (made and stored in the cache when missing).
CutResult run_cut(const CutSetup& s, const CutRunOptions& options = {});

/// The cut on a given specimen (its box must be s.specimen.length × s.specimen.depth).
CutResult run_cut(const CutSetup& s, const Specimen& specimen, const CutRunOptions& options = {});

/// The same, emptying `specimen` once the world is built from it: its arrays are not held beside the world's
/// for the run (issue 17 item 4). The cut scene's call.
CutResult run_cut(const CutSetup& s, Specimen&& specimen, const CutRunOptions& options = {});

/// The genesis recipe of the specimen a cut uses.
GenesisRecipe specimen_recipe(const CutSetup& s);

}  // namespace drillsim::dem::cutting
