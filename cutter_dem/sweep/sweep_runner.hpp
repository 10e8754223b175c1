#pragma once
// Runs the unfinished runs of a sweep and stores each one as it finishes.
//
// Distribution: the runs are dealt to `process_count` processes by index (run i belongs to process
// i mod process_count), so MPI ranks share a sweep without talking to each other until the end;
// within a process the runs share the local cores (one run per thread, dynamic schedule). Every run
// depends only on its own inputs and seed, so the table is the same however the runs were dealt.
//
// A run that throws SimulationError (diverged, cutter bottomed out) is stored as failed with its
// reason and the sweep goes on. Any other exception stops the sweep (it is a bug or bad input).
#include <functional>
#include <vector>

#include "cutter_dem/sweep/run_record.hpp"
#include "cutter_dem/sweep/run_store.hpp"
#include "cutter_dem/sweep/sweep_plan.hpp"

namespace drillsim::dem {

/// Performs one run. Must fill the measured fields of the record; `index`, `seed`, `ok` and
/// `wall_seconds` are filled by the runner. Called concurrently from several threads.
using RunFunction = std::function<RunRecord(const SweepRun&)>;

struct SweepPartition {
  int process = 0;        // this process (MPI rank)
  int process_count = 1;  // MPI size
  int threads = 1;        // concurrent runs in this process
};

struct SweepProgress {
  std::size_t ran = 0;      // runs executed by this call
  std::size_t skipped = 0;  // runs found finished in the store (resumed)
  std::size_t failed = 0;   // runs of this call that failed
};

/// Runs every run of `plan` that belongs to this process and is not in `store` yet.
/// `stop_after` (for tests of interruption) ends the call after that many runs have finished.
SweepProgress run_sweep(const SweepPlan& plan, const RunStore& store, const RunFunction& run,
                        const SweepPartition& part, std::size_t stop_after = 0);

}  // namespace drillsim::dem
