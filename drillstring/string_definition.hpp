#pragma once
// The drillstring as a user describes it: a list of sections from the surface down to the bit,
// plus the mud it hangs in. Plain structs with defaults in their member initialisers and a
// `validate()`; the YAML reader is in drillstring_config.cpp. SI units throughout.
#include <string>
#include <vector>

namespace drillsim::drillstring {

/// What a section is; it changes nothing in the mechanics except for `Vard` (the tool's spring
/// replaces the body's axial stiffness and the tool's force pair acts across it) and `Bit`.
enum class SectionKind { DrillPipe, HeavyWeight, Collar, Vard, Bit };

struct Section {
  SectionKind kind = SectionKind::DrillPipe;
  std::string name;                  // for messages and plots ("5 in drill pipe")
  double length = 0.0;               // m
  double outer_diameter = 0.0;       // m
  double inner_diameter = 0.0;       // m (0 for a solid body)
  double young_modulus = 210e9;      // Pa (steel)
  double shear_modulus = 80.8e9;     // Pa (steel)
  double density = 7850.0;           // kg/m^3 (steel)
  int elements = 1;                  // lumped elements in this section (before the fidelity factor)
  /// Shock-sub / VARD spring stiffness (N/m); 0 means "the body's own EA/L". Only for Vard.
  double spring_stiffness = 0.0;
  /// Extra lumped mass at the bottom of the section (kg), e.g. the bit body or the tool's hammer.
  double extra_mass = 0.0;

  double area() const;           // steel cross-section, m^2
  double polar_moment() const;   // J_p, m^4
  /// Throws InputError naming `where` when a value cannot describe a real section.
  void validate(const std::string& where) const;
};

/// Viscous damping of the string. Element (material) damping is a Kelvin–Voigt time constant, so
/// that c_e = τ k_e for every element whatever its length; mud damping is per metre of string.
struct StringDamping {
  // τ = 2e-4 s gives a damping ratio ζ = ωτ/2 of 1 % at 16 Hz and 6 % at 100 Hz: structural
  // damping of the resolved band, and enough on the chain's unresolved top modes for BDF.
  double axial_time_constant = 2e-4;     // s: c_axial,e = τ EA/L_e
  double torsional_time_constant = 2e-4; // s: c_tors,e = τ GJ/L_e
  double mud_axial = 10.0;               // N s/m per m of string (force per axial speed per length)
  double mud_torsional = 0.02;           // N m s/rad per m of string
};

struct StringDefinition {
  std::string name;
  std::vector<Section> sections;  // from the surface down; the last one is the bit
  double mud_density = 1200.0;    // kg/m^3, for buoyancy (1 - ρ_mud/ρ_steel)
  double gravity = 9.81;          // m/s^2
  StringDamping damping;

  double total_length() const;
  /// Index of the VARD section, or -1 when the string has none.
  int vard_section() const;
  void validate(const std::string& where) const;
};

const char* section_kind_name(SectionKind k);

}  // namespace drillsim::drillstring
