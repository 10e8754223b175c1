#pragma once
// Reads a `scratch` scene (docs/scratch.md):
//
//   scene: scratch
//   cut:                       # the base scratch: the keys of a `cut` scene, inline or a file, without
//     ...                      # loading.control/depth/force, specimen.length/depth, stop and output
//   depths: [0.3 mm, 1 mm, 3 mm]             # or a log-spaced range {min: 0.1 mm, max: 10 mm, count: 9}
//   sizing: {depth_min: 0 m, depth_factor: 6, entry_lengths: 1, steady_lengths: 5}   # scratch_sweep.hpp
//   analysis: {tolerance: 0.25, min_depth: 0 m}   # scratch_analysis.hpp; depths below min_depth not analysed
//
// Every case is built and checked here (CutSetup::validate()): a depth that cannot be run (deeper
// than the cutter's face, ...) is an input error naming `depths` before any work starts.
#include "core/config.hpp"
#include "cutter_dem/scratch/scratch_sweep.hpp"

namespace drillsim::dem::scratch {
ScratchSweepSetup read_scratch_sweep(const Config& root);
}  // namespace drillsim::dem::scratch
