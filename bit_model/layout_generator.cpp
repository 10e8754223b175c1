#include "bit_model/layout_generator.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim::bit {

void LayoutGeneratorParams::validate() const {
  auto fail = [&](const std::string& m) { throw InputError(fmt::format("layout generator '{}': {}", name, m)); };
  if (!(bit_radius > 0)) fail("bit_radius must be > 0");
  if (blades < 1) fail("blades must be >= 1");
  if (!(cutter_diameter > 0)) fail("cutter_diameter must be > 0");
  if (profile_spacing < 0) fail("profile_spacing must be >= 0");
  if (profile_spacing == 0 && cutter_count < 1) fail("give profile_spacing or cutter_count");
  if (!blade_angles.empty() && static_cast<int>(blade_angles.size()) != blades) {
    fail(fmt::format("blade_angles lists {} angles for {} blades", blade_angles.size(), blades));
  }
  const double w = cutter_diameter * std::cos(side_rake);
  if (!(w > 0)) fail("side_rake leaves no swept width");
  if (bit_radius < 0.5 * w) fail("the bit is smaller than one cutter");
}

BitLayout generate_layout(const LayoutGeneratorParams& p) {
  p.validate();
  const double w = p.cutter_diameter * std::cos(p.side_rake);
  const double r0 = p.first_radius >= 0 ? p.first_radius : 0.45 * w;
  const double r_last = p.bit_radius - 0.5 * w;  // the gauge cutter's annulus ends at the bit radius
  int n = p.cutter_count;
  if (p.profile_spacing > 0) n = static_cast<int>(std::lround((r_last - r0) / p.profile_spacing)) + 1;
  if (n < 1) n = 1;
  if (r_last < r0 && n > 1) throw InputError(fmt::format("layout generator '{}': no room for {} cutters", p.name, n));
  const double dr = n > 1 ? (r_last - r0) / (n - 1) : 0.0;
  BitLayout layout;
  layout.name = p.name;
  layout.bit_radius = p.bit_radius;
  // Positions go to the blades in turn; near the axis, where the blades converge, a blade whose
  // cutter would stand in the pocket of one already placed (centres closer than 0.55 T on the
  // face) is skipped for the next one, so the cone is carried by fewer blades, as on real bits.
  auto blade_angle = [&](int b) {
    return p.blade_angles.empty() ? 2.0 * std::numbers::pi * b / p.blades : p.blade_angles[static_cast<std::size_t>(b)];
  };
  int next_blade = 0;
  for (int i = 0; i < n; ++i) {
    const double r = n > 1 ? r0 + dr * i : r0;
    bool placed = false;
    for (int tries = 0; tries < p.blades && !placed; ++tries) {
      const int b = (next_blade + tries) % p.blades;
      const double angle = blade_angle(b) + p.blade_curvature * r;
      bool clear = true;
      for (const auto& o : layout.cutters) {
        const double dx = r * std::cos(angle) - o.radius * std::cos(o.angle);
        const double dy = r * std::sin(angle) - o.radius * std::sin(o.angle);
        if (std::hypot(dx, dy) < 0.55 * p.cutter_diameter) {
          clear = false;
          break;
        }
      }
      if (!clear) continue;
      CutterDef c;
      c.radius = r;
      c.angle = angle;
      c.diameter = p.cutter_diameter;
      c.side_rake = p.side_rake;
      c.back_rake = p.back_rake;
      c.blade = b + 1;
      c.exposure = p.exposure;
      layout.cutters.push_back(c);
      next_blade = b + 1;
      placed = true;
    }
    if (!placed) {
      throw InputError(fmt::format("layout generator '{}': no blade has room for a cutter at r = {:.3g} mm (profile "
                                   "spacing {:.3g} mm is too fine for {} blades of {:.3g} mm cutters)",
                                   p.name, r * 1e3, dr * 1e3, p.blades, p.cutter_diameter * 1e3));
    }
  }
  layout.name_cutters();
  layout.validate(fmt::format("layout generator '{}'", p.name));
  return layout;
}

}  // namespace drillsim::bit
