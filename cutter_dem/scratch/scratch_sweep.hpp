#pragma once
// A scratch sweep: the same scratch cut (loading.control: depth, cutting/cut_setup.hpp) at several
// depths of cut, each on a specimen sized to its depth (docs/scratch.md).
//
// Sizing of the case at depth d (R_max = R_min · radius_ratio, l_c = the cutter's flank length,
// s = max(d, l_c), the scale of the cut):
//   cut length       L_cut = (entry_lengths + steady_lengths) · s      defaults 1 + 5: five cutter
//                    lengths of steady cutting after one of entry (the steady window is found by
//                    the cut itself, core/steady_state.hpp);
//   specimen depth   D = max(depth_min, depth_factor · d)               defaults 20 R_max, 6 d;
//   specimen length  L = start_offset + front reach of the cutter + L_cut + 6 R_max
//                    (what CutSetup::validate() asks for, with a margin of two grains).
// The stop rule is the cut length (no duration limit); no snapshots. Each case costs about
// (particles in L × D) × (L_cut / V) / Δt particle-steps: bounded by the deepest depth.
//
// The distinct specimens are made (or read from the cache) first, one per thread; then the cases run
// one per thread (OpenMP, dynamic schedule, deepest first), each cut single-threaded;
// each case depends only on its own setup (same material seed for all), so the results do not
// depend on the thread count. A case that throws SimulationError is recorded (ok = false, its
// reason, NaN figures) and the sweep goes on; any other exception stops it.
#include <functional>
#include <string>
#include <vector>

#include "cutter_dem/cutting/cut_result.hpp"
#include "cutter_dem/cutting/cut_setup.hpp"

namespace drillsim::dem::scratch {

struct ScratchSizing {
  double depth_min = 0;          // m, minimum specimen depth; 0: 20 R_max
  double depth_factor = 6;       // specimen depth >= depth_factor · d
  double entry_lengths = 1;      // cut length in units of max(d, l_c) before the steady part
  double steady_lengths = 5;     // and of steady cutting after it
};

struct ScratchSweepSetup {
  cutting::CutSetup base;        // the base scratch cut; depth, specimen size and stop set per case
  std::vector<double> depths;    // m, strictly increasing
  ScratchSizing sizing;
  double tolerance = 0.25;       // relative tolerance of the analysis (scratch_analysis.hpp)
  // Depths below this are run and written but left out of the analysis (e.g. depths below the
  // grains' resolution); 0: every depth is analysed.
  double analysis_min_depth = 0; // m
};

/// The cut of the case at depth d (sized as above). Pure; the caller validates it.
cutting::CutSetup scratch_case(const ScratchSweepSetup& s, double depth_m);

struct ScratchCase {
  double depth_m = 0;
  bool ok = false;
  std::string failure_reason;    // the SimulationError's message when !ok
  cutting::CutFigures figures;   // NaN specific energy, drag ratio and forces when !ok
  double specimen_length_m = 0, specimen_depth_m = 0, cut_length_m = 0;
  std::size_t particles = 0;
  long steps = 0;
  double loop_seconds = 0, particle_steps_per_second = 0;
  double wall_seconds = 0;       // the whole case: specimen (made or read) and cut, s
  bool specimen_reused = false;
};

/// Runs every case (`threads` at a time). `progress(done, total)` is called from one thread.
std::vector<ScratchCase> run_scratch_sweep(const ScratchSweepSetup& s, int threads,
                                           const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace drillsim::dem::scratch
