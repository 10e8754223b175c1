#pragma once
// The UCS / biaxial test on a bonded specimen (design: cutter_dem.md, "UCS / biaxial test").
//   - bonds installed on the genesis packing, box removed, specimen relaxed (release);
//   - two platens (velocity walls) close at platen_speed each; sides free (UCS) or servo walls
//     at the confining stress (biaxial; the platens first servo to it too);
//   - axial stress = mean platen force / initial width (2D, unit thickness: Pa), axial strain
//     from the platen gap, lateral strain from gauge grains on both sides (UCS) or the side
//     walls (biaxial);
//   - stops after the peak when the stress falls below post_peak_fraction × peak.
#include <functional>
#include <string>
#include <vector>

#include "cutter_dem/engine/particle_snapshot.hpp"
#include "cutter_dem/engine/world.hpp"
#include "cutter_dem/genesis/specimen.hpp"
#include "cutter_dem/material/material.hpp"
#include "cutter_dem/ucs/ucs_analysis.hpp"
#include "cutter_dem/ucs/ucs_settings.hpp"

namespace drillsim::dem {

/// Particle state kept for snapshots and pictures.
struct UcsResult {
  UcsCurve curve;
  UcsFigures figures;
  ResidualStrength residual;  // on σ_axial (σ3 included); reached only when run to large strain
  std::vector<BrokenBond> cracks;
  ParticleSnapshot start, peak, end;
  std::size_t particles = 0, bonds = 0;
  long steps = 0;
  double timestep = 0, critical_timestep = 0, loop_seconds = 0;
  double particle_steps_per_second = 0;
  double width0 = 0, height0 = 0;
  std::string stop_reason;
};

/// Runs the test. `progress(fraction)` is called now and then (may be empty).
UcsResult run_ucs_test(const Specimen& specimen, const Material& material, const UcsSettings& s,
                       const std::function<void(double, const std::string&)>& progress = {});

}  // namespace drillsim::dem
