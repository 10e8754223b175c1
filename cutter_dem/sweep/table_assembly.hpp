#pragma once
// Turns the stored runs of a finished sweep into a surrogate table.
//
// At each grid point with R realisations (the fixed list, or with adaptive seeds the seeds the point
// used, seed_rule.hpp; the table's /cases/seeds lists them and /cases/seed_stop says why it stopped):
//   value = mean over the realisations of each run's steady-state mean;
//   std   = the standard error of that value: for R >= 2, the sample standard deviation over the
//           realisations divided by sqrt(R) (it contains the within-run noise as well as the
//           specimen scatter); for R = 1, the run's own batch-means standard error.
// A point is failed when any of its runs failed (a divergence at one seed is a warning about the
// whole point), or missing when a run it needs has not been stored yet.
#include <string>

#include "core/surrogate_table.hpp"
#include "cutter_dem/sweep/run_store.hpp"
#include "core/scratch_inversion.hpp"
#include "cutter_dem/sweep/sweep_plan.hpp"

namespace drillsim::dem {

SurrogateTable assemble_table(const SweepPlan& plan, const RunStore& store, const std::string& recipe);

/// A table made from scratches (decision 102): the plan's first axis is the scratches' depth; each
/// point's realisations are averaged as above (thrust and F_h), then each column (one value of
/// every later axis) is inverted at the table's `forces` (scratch_inversion.hpp). The table's axes
/// are force, then the plan's after depth; its scratch_source holds the scratches. A force above
/// the column's deepest scratch holds its values and a force below the shallowest reads the origin's
/// line, each case noting it (TableCase::note); a column with a pending scratch stays pending; a
/// failed scratch is left out of its column's inversion and named in the notes.
SurrogateTable assemble_scratch_table(const SweepPlan& plan, const std::vector<double>& forces, BelowShallowest below,
                                      const RunStore& store, const std::string& recipe);

}  // namespace drillsim::dem
