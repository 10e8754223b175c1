#pragma once
// What one sweep run (one realisation at one grid point) produced.
#include <cstdint>
#include <string>

namespace drillsim::dem {

struct RunRecord {
  std::size_t index = 0;                          // run index (SweepRun::index)
  bool ok = false;                                // false: the run failed; `failure_reason` says why
  std::string failure_reason;
  std::uint64_t seed = 0;
  double mean_cut_depth_m = 0.0;                  // over the steady window
  double mean_cut_depth_stderr_m = 0.0;           // batch-means standard error
  double mean_horizontal_force_N_per_m = 0.0;
  double mean_horizontal_force_stderr_N_per_m = 0.0;
  std::int64_t cracks_tensile = 0;
  std::int64_t cracks_shear = 0;
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;         // the run's DEM throughput
};

}  // namespace drillsim::dem
