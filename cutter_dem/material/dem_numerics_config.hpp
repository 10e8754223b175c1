#pragma once
// Reads DemNumerics (engine/dem_numerics.hpp) from a scene section: `damping` (local | dashpots),
// `local_damping`, `restitution`, `timestep_safety`, `skin`; unknown values and out-of-range
// numbers are errors naming the file, line and key.
#include "core/config.hpp"
#include "cutter_dem/engine/dem_numerics.hpp"

namespace drillsim::dem {

DemNumerics read_dem_numerics(const Config& section, DemNumerics defaults);

}  // namespace drillsim::dem
