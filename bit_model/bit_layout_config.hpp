#pragma once
// YAML -> BitLayout. A layout file (configs/bits/*.yaml) holds either a list of cutters
//   name: lab_2cutter_36mm
//   bit_diameter: 36 mm            (or bit_radius)
//   defaults: {diameter: 13 mm, back_rake: 20 deg, side_rake: 0 deg, exposure: 4 mm}
//   cutters:
//     - {radius: 4.5 mm, angle: 0 deg, blade: 1}
//     - {radius: 11.5 mm, angle: 180 deg, blade: 2, diameter: 13 mm}
// or the parameters of the generator
//   generate: {blades: 6, cutter_diameter: 13 mm, profile_spacing: 2.1 mm, back_rake: 20 deg, ...}
#include "bit_model/bit_layout.hpp"
#include "bit_model/layout_generator.hpp"
#include "core/config.hpp"

namespace drillsim::bit {
/// Reads and validates a layout; errors name the file, line and key.
BitLayout read_bit_layout(const Config& c);
LayoutGeneratorParams read_layout_generator(const Config& c, double bit_radius, const std::string& name);
}  // namespace drillsim::bit
