#pragma once
// Reads the keys of a `cut` scene (docs/cutting.md, "Scene keys") into a CutSetup. The table
// sweep reads its base cut with the same function from a `cut:` child map.
#include "core/config.hpp"
#include "cutter_dem/cutting/cut_setup.hpp"

namespace drillsim::dem::cutting {

/// How the caller uses the cut it reads.
struct CutReadOptions {
  // A scratch sweep (cutter_dem/scratch/) sets the control and the depth of each case itself: the
  // cut is read as a scratch (control: depth) with a placeholder depth of R_min, and
  // loading.control, loading.depth and loading.force are refused, naming the key.
  bool depth_set_by_caller = false;
  // Who sets it, for the message refusing those keys.
  const char* depth_set_by = "the scratch sweep sets the control and the depth of every case (from `depths`)";
  // A table sweep replaces the force and the speed at each grid point: `specimen.size: auto` is
  // sized for these (its largest), N/m and m/s; 0: the cut's own loading.
  double size_for_force = 0.0;
  double size_for_speed = 0.0;
};

CutSetup read_cut_setup(const Config& root, const CutReadOptions& options = {});

/// Reads a cutter map (configs/cutters/*.yaml).
CutterGeometry read_cutter(const Config& c);

}  // namespace drillsim::dem::cutting
