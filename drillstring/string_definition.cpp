#include "drillstring/string_definition.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim::drillstring {

double Section::area() const {
  return std::numbers::pi / 4.0 * (outer_diameter * outer_diameter - inner_diameter * inner_diameter);
}

double Section::polar_moment() const {
  return std::numbers::pi / 32.0 * (std::pow(outer_diameter, 4) - std::pow(inner_diameter, 4));
}

void Section::validate(const std::string& where) const {
  auto bad = [&](const std::string& what) { throw InputError(fmt::format("{}: section '{}': {}", where, name, what)); };
  if (!(length > 0.0)) bad("length must be > 0");
  if (!(outer_diameter > 0.0)) bad("outer diameter must be > 0");
  if (!(inner_diameter >= 0.0 && inner_diameter < outer_diameter)) bad("inner diameter must be in [0, OD)");
  if (!(young_modulus > 0.0 && shear_modulus > 0.0 && density > 0.0)) bad("E, G and density must be > 0");
  if (elements < 1) bad("needs at least 1 element");
  if (spring_stiffness < 0.0) bad("spring stiffness must be >= 0");
  if (spring_stiffness > 0.0 && kind != SectionKind::Vard) bad("only a VARD section has a spring stiffness");
  if (extra_mass < 0.0) bad("extra mass must be >= 0");
}

double StringDefinition::total_length() const {
  double L = 0.0;
  for (const auto& s : sections) L += s.length;
  return L;
}

int StringDefinition::vard_section() const {
  for (std::size_t i = 0; i < sections.size(); ++i)
    if (sections[i].kind == SectionKind::Vard) return static_cast<int>(i);
  return -1;
}

void StringDefinition::validate(const std::string& where) const {
  if (sections.empty()) throw InputError(where + ": a drillstring needs at least one section");
  int vards = 0;
  for (const auto& s : sections) {
    s.validate(where);
    if (s.kind == SectionKind::Vard) {
      ++vards;
      if (s.elements != 1) throw InputError(where + ": the VARD section is one element (its two end nodes carry the force pair)");
    }
  }
  if (vards > 1) throw InputError(where + ": at most one VARD section");
  for (std::size_t i = 0; i + 1 < sections.size(); ++i)
    if (sections[i].kind == SectionKind::Bit) throw InputError(where + ": the bit must be the last section");
  int elastic = 0;
  for (const auto& s : sections) elastic += s.kind != SectionKind::Bit && s.kind != SectionKind::Vard;
  if (elastic == 0) throw InputError(where + ": a string needs at least one pipe, heavy-weight or collar section");
  if (!(mud_density >= 0.0)) throw InputError(where + ": mud density must be >= 0");
  if (!(gravity >= 0.0)) throw InputError(where + ": gravity must be >= 0");
  if (damping.axial_time_constant < 0 || damping.torsional_time_constant < 0 || damping.mud_axial < 0 ||
      damping.mud_torsional < 0)
    throw InputError(where + ": damping coefficients must be >= 0");
}

const char* section_kind_name(SectionKind k) {
  switch (k) {
    case SectionKind::DrillPipe: return "drill_pipe";
    case SectionKind::HeavyWeight: return "heavy_weight";
    case SectionKind::Collar: return "collar";
    case SectionKind::Vard: return "vard";
    case SectionKind::Bit: return "bit";
  }
  return "?";
}

}  // namespace drillsim::drillstring
