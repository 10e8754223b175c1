#pragma once
// YAML → the drillstring's plain structs (the only drillstring files that see YAML).
//
// A drillstring file (configs/drillstrings/*.yaml):
//   name, mud_density, gravity, steel: {young_modulus, shear_modulus, density},
//   damping: {axial_time_constant, torsional_time_constant, mud_axial_N_s_per_m2, mud_torsional_N_m_s_per_m},
//   sections: [{kind: drill_pipe|heavy_weight|collar|vard|bit, name, length, od, id, elements,
//               spring_stiffness (vard), extra_mass, young_modulus, shear_modulus, density}, ...]
// A drill scene: drillstring (file or map), bit, vard, operation, contact, solver, time, cutters
// (see docs/drillstring.md for every key and its default).
#include <filesystem>
#include <memory>
#include <string>

#include "core/config.hpp"
#include "drillstring/bit_response.hpp"
#include "drillstring/detournay_bit.hpp"
#include "drillstring/drill_setup.hpp"

namespace drillsim::drillstring {

StringDefinition read_string_definition(const Config& c);

/// Everything of a drill scene except `bit` (which the app reads, since a bit-model bit needs
/// modules the drillstring must not know).
DrillSetup read_drill_setup(const Config& scene);

/// The bits the drillstring can make on its own: analytic laws and a response-surface file.
struct BitSpec {
  std::string kind = "detournay";  // detournay | velocity_weakening | constant_torque | response_surface
  DetournayBitParameters detournay;
  double constant_torque = 5e3;        // N m (constant_torque)
  double constant_rop_per_rev = 2e-3;  // m/rev (constant_torque)
  std::filesystem::path file;          // response_surface: HDF5 table
  bool allow_clamp = false;
};
/// Reads `bit:` of kinds this module knows; the bit radius defaults to half the bit section's OD.
BitSpec read_bit_spec(const Config& bit, const StringDefinition& string);
std::unique_ptr<BitResponse> make_bit(const BitSpec& spec);

}  // namespace drillsim::drillstring
