#pragma once
// Reads the keys of a `cut` scene (docs/cutting.md, "Scene keys") into a CutSetup. The table
// sweep reads its base cut with the same function from a `cut:` child map.
#include "core/config.hpp"
#include "cutter_dem/cutting/cut_setup.hpp"

namespace drillsim::dem::cutting {

CutSetup read_cut_setup(const Config& root);

/// Reads a cutter map (configs/cutters/*.yaml).
CutterGeometry read_cutter(const Config& c);

}  // namespace drillsim::dem::cutting
