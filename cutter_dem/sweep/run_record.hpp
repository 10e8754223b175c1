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
  // The thrust: the downward force that holds the cutter where it cut (the rock's upward push plus
  // the fluid pressure's push on the cutter, CutFigures::mean_thrust_N_per_m) — a scratch's output,
  // about the applied force of a force-controlled run. NaN in a run stored before it was recorded.
  double mean_thrust_N_per_m = 0.0;
  double mean_thrust_stderr_N_per_m = 0.0;
  std::int64_t cracks_tensile = 0;
  std::int64_t cracks_shear = 0;
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;         // the run's DEM throughput
};

}  // namespace drillsim::dem
