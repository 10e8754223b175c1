#pragma once
// The angle of repose of the model's debris: the calibration test of the rolling resistance
// (issue #12). A square column of loose grains (the material's sizes, density and friction, no
// bonds) stands on a rough floor against a fixed wall; its other wall is removed and it slumps
// (a dam break, the "collapse against a wall" method of measuring repose: with an aspect ratio
// about 1 the slope left is the static one, a taller column runs out flatter). The angle of the
// free slope is measured once the grains have come to rest. Used by the test and the study.
#include <cstdint>

#include "cutter_dem/material/material.hpp"

namespace drillsim::dem {

struct ReposeSettings {
  int columns = 20, rows = 20;      // grains of the column, on a lattice of spacing 2 R_max
  double contact_modulus = 5e6;     // Pa: far softer than rock, for a large Δt (overlaps < 1e-3 R under the
                                    //   pile's weight); the angle is a friction and shape property
  double restitution = 0.3;         // of the collisions (dashpots), so the pile comes to rest
  double gravity = 9.81;            // m/s²
  double settle_time = 1.5;         // s after the release
  double dam_speed = 0.1;           // m/s the dam is drawn back at (0: removed at once, a dam break)
  std::uint64_t seed = 1;           // the radii and the lattice jitter
};

struct ReposeResult {
  double angle_rad = 0;                            // of the free slope, from a line fitted to its surface
  double height_m = 0, width_m = 0;                // of the pile at rest
  double kinetic_energy_J_per_m = 0;               // at the end (the pile is at rest when ~0)
  int grains = 0;
};

/// The pile of `m`'s grains (friction, rolling friction, sizes, density) under `s`.
ReposeResult repose_pile(const Material& m, const ReposeSettings& s = {});

}  // namespace drillsim::dem
