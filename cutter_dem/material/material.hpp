#pragma once
// The bonded-particle material (Potyondy & Cundall 2004): micro-parameters of contacts and
// parallel bonds, and the grain size distribution. Plain struct, read by material_config.cpp.
#include <cstdint>
#include <string>

#include "cutter_dem/engine/grain_crushing.hpp"

namespace drillsim::dem {

struct Material {
  std::string name = "carthage_limestone";
  double bulk_density = 2620.0;         // kg/m³ (particle density = bulk/(1 − porosity))
  double contact_modulus = 83e9;        // E_c, Pa (k_n = E_c·2 min R·t/(R_A+R_B))
  double contact_stiffness_ratio = 3.8; // k_n/k_s
  double friction = 0.5;                // μ between particles
  // μ_r of the rolling resistance of unbonded contacts (engine/rolling_resistance.hpp), grains and
  // cutter alike: broken rock is angular and does not roll like disks. 0: free rolling (as PFC's
  // linear model; the value before 2026-12-17).
  double rolling_friction = 0.0;
  double bond_modulus = 83e9;           // Ē_c, Pa
  double bond_stiffness_ratio = 3.8;    // k̄_n/k̄_s
  double bond_radius_multiplier = 1.0;  // λ̄
  double tensile_strength_mean = 91e6, tensile_strength_sd = 20e6;  // σ̄_c, Pa
  double shear_strength_mean = 91e6, shear_strength_sd = 20e6;      // τ̄_c (cohesion c̄), Pa
  double bond_friction_angle = 0.0;     // φ̄, rad
  // What a broken bond leaves (engine/bond_interface.hpp): false, its pair's disk contact only
  // (Potyondy & Cundall 2004; the model before 2026-12-18); true, its faces as well, carrying
  // compression, bending and friction μ_i until they open by more than the limit × R̄.
  bool broken_interface = false;
  double interface_friction = 0.5;       // μ_i (default: the grains' friction)
  double interface_opening_limit = 0.1;  // × R̄
  // φ_S: the share of the grains' touching pairs that start as faces without a bond (slits,
  // Potyondy 2012's slit elements): they lower the tensile strength more than the compressive.
  double slit_fraction = 0.0;
  double radius_min = 1.4e-3;           // R_min, m
  double radius_ratio = 1.66;           // R_max/R_min
  std::string radius_distribution = "uniform";  // or "normal" (clipped to [R_min, R_max])
  // Crushable grains (engine/grain_crushing.hpp): off unless `grain_crushing.strength` is given.
  // Acts in the cut only (genesis, UCS, Brazilian and toughness tests keep unbreakable grains).
  GrainCrushing crushing;
  std::uint64_t seed = 1;               // bond strengths (and, through genesis, the packing)
  /// Throws InputError naming the field when a combination is impossible.
  void validate() const;
};

}  // namespace drillsim::dem
