#pragma once
// Everything one cut needs, as plain data (read from a scene by cut_config.cpp; the table sweep
// copies a base CutSetup and overrides force, speed, pressure and seed).
//
// The sequence (design: cutter_dem.md, "Cutting"):
//   release   the bonded specimen relaxes between fixed walls (left, right, bottom), top free;
//   settle    the cutter sits on the surface near the left end; the vertical force and the
//             pressure are ramped up over `ramp_time` and held until `settle_time` (cutter damped);
//   cut       t = 0: the horizontal velocity V(t) is imposed, F(t), P(t) follow their profiles;
//             the cutter's vertical motion is dynamic (mass, F, the rock's reaction, the pressure).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/time_profile.hpp"
#include "cutter_dem/cutting/cut_frame.hpp"
#include "cutter_dem/cutting/cutter_geometry.hpp"
#include "cutter_dem/cutting/debris_rule.hpp"
#include "cutter_dem/cutting/surface_pressure.hpp"
#include "cutter_dem/engine/dem_numerics.hpp"
#include "cutter_dem/material/material.hpp"

namespace drillsim::dem::cutting {

struct SpecimenBox {
  double length = 0.3;             // along the cut, m
  double depth = 0.05;             // m
  double isotropic_stress = 1e6;   // installed at genesis, Pa (about 1% of UCS)
  long release_steps = 3000;       // relaxation after the bonds are made
};

struct CutStopRule {
  double duration = 0.125;         // s of cutting (0: no limit)
  double cut_length = 0.0;         // m travelled (0: no limit); the first limit reached stops
  double stderr_tolerance = 0.0;   // > 0: stop once the mean depth's standard error / mean falls below
  double min_duration = 0.02;      // s, before the tolerance rule may stop the run
};

enum class CutControl { Force, Depth };

struct CutSetup {
  Material material;               // includes R_min and the seed
  SpecimenBox specimen;
  CutterGeometry cutter;
  double start_offset = 0.02;      // m from the left wall to the tip at the start
  TimeProfile force = TimeProfile::constant(1e6);    // F(t), vertical, downward, N/m
  TimeProfile speed = TimeProfile::constant(2.0);    // V(t), horizontal, m/s
  TimeProfile bhp = TimeProfile::constant(0.0);      // P(t), the bottomhole pressure on the rock surface, Pa
  double ramp_time = 1e-3;         // s, F and P ramped from 0 in the settle phase
  double settle_time = 2e-3;       // s, whole settle phase (ramp included)
  double settle_damping = 0.7;     // local damping of the cutter while it settles (0..1)
  // While cutting, an optional dashpot −c v_y on the cutter's vertical motion (e.g. the drill
  // collars' axial impedance ρcA shared among the cutters, ~1e6 N·s/m per metre of thickness).
  // Off by default: with grains of a millimetre it holds a lightly loaded cutter off the rock (its
  // descent is limited to F/c), docs/cutting.md, "Vertical dynamics".
  double vertical_damping = 0.0;   // N·s/m per metre of thickness
  double confining_stress = 0.0;   // Pa; > 0: the side walls are servo walls holding it
  double cleaning_fraction = 0.0;  // of the fully debonded particles behind the cutter, removed
  // What is removed of the loose debris (debris_rule.hpp: keep, junk_slot, above_surface, side_flow),
  // and side_flow's cutter width and angle of repose (its cap h_s = (D/2)·tan φ_c over the surface).
  DebrisRule debris = DebrisRule::keep;
  SideFlow side_flow;
  // The frame of the run (cut_frame.hpp): the cutter moves at V (default), or the rock at −V with
  // the cutter held horizontally (the Galilean test; docs/cutting.md).
  CutFrameKind frame = CutFrameKind::MovingCutter;
  // What holds the cutter vertically: `force` (F(t) down, its vertical motion dynamic: the depth is
  // the output) or `depth` (a scratch test: the tip held at depth_of_cut below the mean reference
  // surface, starting in a pocket cut to that depth; the forces are the output: ε = F_h/(w d),
  // ζ = F_v/F_h). docs/cutting.md, "Scratch".
  CutControl control = CutControl::Force;
  double depth_of_cut = 0.0;       // m, control depth (at the start; the nominal depth of ε = F_h/(w d))
  // A scratch whose depth varies in time (loading.depth given as a profile; the drill scene's DEM
  // check of a scratch table): the tip follows d(t) below the mean surface, depth_of_cut is d(0)
  // and ε uses the profile's time mean. Constant (kind Constant): the tip is held at depth_of_cut.
  TimeProfile depth_profile = TimeProfile::constant(0.0);
  bool depth_varies() const { return control == CutControl::Depth && depth_profile.kind() != TimeProfile::Kind::Constant; }
  /// The depth ε is quoted at: depth_of_cut, or the varying profile's time mean.
  double nominal_depth_of_cut() const { return depth_varies() ? depth_profile.mean() : depth_of_cut; }
  // Fidelity and numerics.
  DemNumerics numerics;            // dissipation (local α 0.7 by default), Δt safety, skin (engine/dem_numerics.hpp)
  double wall_modulus = 83e9;      // specimen walls' contact modulus, Pa (k_n = modulus · t)
  PressureSettings pressure_method;
  long pressure_update_steps = 100; // steps between surface/pressure updates
  double output_interval = 2e-5;   // s between time-series samples
  std::vector<double> snapshot_times;  // s of cutting at which particle snapshots are kept
  CutStopRule stop;
  int threads = 1;                 // OpenMP threads inside this run (results do not depend on it)

  /// The loads in time with the scene keys they are read from: force, speed, pressure and a scratch's
  /// depth (a constant has no period; the depth is constant unless it varies).
  struct LoadProfile {
    const char* key;
    const TimeProfile* profile;
  };
  std::array<LoadProfile, 4> load_profiles() const {
    return {{{"loading.force", &force}, {"loading.speed", &speed}, {"loading.pressure", &bhp},
             {"loading.depth", &depth_profile}}};
  }

  /// One impossible or unstable combination: the scene key it is best reported at (dotted, from the
  /// cut's root: "stop.duration", "output.snapshot_times", "specimen.length") and what is wrong.
  struct Problem {
    std::string key;
    std::string message;
  };
  /// Every problem found (empty when the setup can run). The scene reader reports each at its key.
  std::vector<Problem> problems() const;
  /// Throws InputError naming the field for the first problem found (problems()).
  void validate() const;
};

/// Canonical text of everything that decides the result except F, V and P (material, specimen,
/// cutter, numerics, stop rule): the table sweep hashes it with its grid.
std::string cut_recipe(const CutSetup& s);

}  // namespace drillsim::dem::cutting

namespace drillsim::dem::cutting {
/// A lower estimate of the run's timestep (smallest grain, six stiff neighbours), s: used to
/// refuse profiles the DEM cannot resolve before any work starts.
double estimated_timestep(const CutSetup& s);
/// Why the DEM cannot follow profile `p` at timestep dt (its shortest period under 20 steps), or "".
std::string unresolved_profile(const TimeProfile& p, double dt);
}  // namespace drillsim::dem::cutting
