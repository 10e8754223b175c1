#pragma once
// A PDC bit layout: the bit radius and its cutters, as plain definitions (SI, radians).
// Layouts come from YAML (bit_layout_config.hpp) or from a few parameters (layout_generator.hpp);
// `validate()` is the one place that decides what a usable layout is.
#include <optional>
#include <string>
#include <vector>

namespace drillsim::bit {

struct CutterDef {
  std::string name;                 // for messages, reports and plots ("b2c5"); filled in when empty
  double radius = 0.0;              // m, radial distance of the cutter centre from the bit axis
  double angle = 0.0;               // rad, angular position on the bit face (for force balance)
  double diameter = 0.0;            // m, cutter diameter T
  double side_rake = 0.0;           // rad, λ: the swept width is w = T cos λ
  double back_rake = 0.0;           // rad: picks the surrogate table (one table per cutter geometry)
  int blade = 0;                    // blade number (reports and plots)
  std::optional<double> exposure;   // m, how far the cutter stands out; a deeper cut is flagged

  /// Swept width w = T cos λ (m).
  double swept_width() const;
};

struct BitLayout {
  std::string name;
  double bit_radius = 0.0;          // m, R_b (the hole radius)
  std::vector<CutterDef> cutters;

  /// Checks the layout; throws InputError naming the cutter (index and name) that is wrong:
  /// non-finite or non-positive sizes, side rake of 90° or more, a swept annulus reaching beyond
  /// the bit radius, two cutters in the same place (centres on the face closer than half their
  /// mean diameter: one pocket). `where` prefixes messages (the file, the generator).
  void validate(const std::string& where = "bit layout") const;
  /// Names empty cutter names "c<index>" (1-based) or "b<blade>c<index>".
  void name_cutters();
};

}  // namespace drillsim::bit
