#pragma once
// Small, fast cuts for the tests: a short, shallow specimen (70 x 30 mm, R_min 1 mm, ~300 grains)
// and a small cutter (6 mm).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/summary.hpp"
#include "cutter_dem/cutting/cut_run.hpp"

namespace drillsim::dem::cutting::test_cuts {

inline CutSetup small_cut(double force_N_per_m, double duration_s = 0.01) {
  CutSetup s;
  s.material.radius_min = 1.0e-3;
  s.specimen.length = 0.07;
  s.specimen.depth = 0.03;
  s.specimen.release_steps = 1500;
  s.start_offset = 0.01;
  s.cutter.height = 0.006;
  s.cutter.length = 0.006;
  s.cutter.blade_height = 0.03;  // the blade these tests were written with (the default has none)
  s.force = TimeProfile::constant(force_N_per_m);
  s.speed = TimeProfile::constant(2.0);
  s.ramp_time = 0.5e-3;
  s.settle_time = 1e-3;
  s.output_interval = 5e-5;
  s.stop.duration = duration_s;
  return s;
}

/// A cut summary's energy parts (issue #12 item 9) with the residual sum to the input, and the residual is
/// under 2 % of it.
// The small test scratch at pressure: R_min 1 mm, 70 x 30 mm, a 6 mm cutter with a 0.4 mm chamfer and no
// blade, 4 mm deep (d/R_min 4) for 15 ms at 2 m/s, relative damping, at 20 MPa (the cutter stays on the
// rock: a steadier mean), with the side-flow cap of a 6 mm cutter.
inline CutSetup pressed_scratch(std::uint64_t seed) {
  CutSetup s = small_cut(1.0);
  s.material.seed = seed;
  s.control = CutControl::Depth;
  s.depth_of_cut = 4e-3;
  s.numerics.damping = DampingKind::Relative;
  s.bhp = TimeProfile::constant(20e6);
  s.stop.duration = 15e-3;
  s.cutter.chamfer_length = 0.4e-3;
  s.cutter.blade_height = 0.0;
  s.debris = DebrisRule::side_flow;
  s.side_flow.cutter_width = 6e-3;
  return s;
}

inline void expect_energy_parts_sum_to_the_input(const Summary& sm) {
  double parts = 0;
  for (const char* k : {"energy_kinetic_J_per_m", "energy_strain_J_per_m", "energy_friction_J_per_m",
                        "energy_damping_J_per_m", "energy_bonds_J_per_m", "energy_removed_J_per_m",
                        "energy_crushing_J_per_m"}) {
    ASSERT_TRUE(sm.has(k)) << k;
    parts += sm.number(k);
  }
  const double input = sm.number("energy_input_J_per_m");
  EXPECT_GT(input, 0.0);
  EXPECT_NEAR(parts - sm.number("energy_residual_J_per_m"), input, 1e-9 * input);
  EXPECT_LT(std::fabs(sm.number("energy_residual_J_per_m")), 0.02 * input);
}

}  // namespace drillsim::dem::cutting::test_cuts
