#pragma once
// A layout from a few parameters, the way a designer first sketches a PDC bit: cutter positions
// spaced evenly in radius from near the axis to the gauge, dealt out to the blades in turn
// ("spiral" order: position 1 on blade 1, position 2 on blade 2, ...), so that consecutive swept
// annuli overlap when the profile spacing is below the swept width. Blades may curve: a cutter's
// angle is its blade's angle plus `blade_curvature` × radius.
#include <optional>
#include <string>
#include <vector>

#include "bit_model/bit_layout.hpp"

namespace drillsim::bit {

struct LayoutGeneratorParams {
  std::string name = "generated";
  double bit_radius = 0.10795;        // m (8.5 in bit)
  int blades = 6;
  double cutter_diameter = 13e-3;     // m
  double profile_spacing = 0.0;       // m, radial step between consecutive positions; 0: from cutter_count
  int cutter_count = 0;               // used when profile_spacing is 0
  double first_radius = -1.0;         // m, centre of the innermost cutter; < 0: 0.45 × swept width
  double back_rake = 0.349065850398866;  // rad (20°)
  double side_rake = 0.0;             // rad
  double blade_curvature = 0.0;       // rad/m, angle added per metre of radius (curved blades)
  std::vector<double> blade_angles;   // rad, one per blade; empty: evenly spaced from 0
  std::optional<double> exposure;     // m

  void validate() const;              // throws InputError naming the parameter
};

/// The layout (validated).
BitLayout generate_layout(const LayoutGeneratorParams& p);

}  // namespace drillsim::bit
