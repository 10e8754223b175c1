#pragma once
// The UCS / biaxial test: specimen size, loading and when to stop (plain struct).
#include <string>

#include "cutter_dem/engine/dem_numerics.hpp"

namespace drillsim::dem {

struct UcsSettings {
  double width = 0.05, height = 0.1;   // specimen box, m
  double isotropic_stress = 1e6;       // Pa, installed at genesis (about 1% of UCS)
  double platen_speed = 0.05;          // m/s, each platen (closing speed is twice this)
  double confining_stress = 0.0;       // Pa; > 0: biaxial test with servo side walls
  DemNumerics numerics;                // local damping α 0.7 (PFC's quasi-static default), Δt safety 0.8
  double platen_stiffness_factor = 10; // platen k_n = factor × E_c t (much stiffer than the rock)
  double platen_friction = 0.0;        // frictionless platens (ideal end conditions)
  double post_peak_fraction = 0.6;     // stop when the stress has fallen to this fraction of the peak
  double max_axial_strain = 0.02;      // or at this strain
  long record_every = 50;              // steps between curve points
  long release_steps = 3000;           // relaxation after the box is removed (bonds installed)
  std::size_t min_parallel_particles = 4096;  // engine setting (tests lower it to exercise threads)
  void validate() const;
};

}  // namespace drillsim::dem
