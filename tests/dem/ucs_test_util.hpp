#pragma once
// The small, fast UCS test the DEM tests share: a 25 × 50 mm specimen (R_min 1.4 mm, ~110 grains),
// platens at 0.1 m/s, Δt at 0.9 of critical, a short release: a few seconds per run.
#include "cutter_dem/ucs/ucs_settings.hpp"

namespace drillsim::dem::test_ucs {

inline UcsSettings small_settings(double confining_stress = 0.0) {
  UcsSettings s;
  s.width = 0.025;
  s.height = 0.05;
  s.platen_speed = 0.1;
  s.numerics.timestep_safety = 0.9;
  s.release_steps = 1000;
  s.confining_stress = confining_stress;
  return s;
}

}  // namespace drillsim::dem::test_ucs
