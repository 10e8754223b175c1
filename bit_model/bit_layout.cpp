#include "bit_model/bit_layout.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim::bit {

double CutterDef::swept_width() const { return diameter * std::cos(side_rake); }

void BitLayout::name_cutters() {
  for (std::size_t i = 0; i < cutters.size(); ++i) {
    if (!cutters[i].name.empty()) continue;
    cutters[i].name = cutters[i].blade > 0 ? fmt::format("b{}c{}", cutters[i].blade, i + 1) : fmt::format("c{}", i + 1);
  }
}

void BitLayout::validate(const std::string& where) const {
  auto fail = [&](const std::string& msg) { throw InputError(fmt::format("{}: {}", where, msg)); };
  if (!(std::isfinite(bit_radius) && bit_radius > 0)) fail(fmt::format("bit radius must be > 0 (got {:g} m)", bit_radius));
  if (cutters.empty()) fail("the bit has no cutters");
  for (std::size_t i = 0; i < cutters.size(); ++i) {
    const CutterDef& c = cutters[i];
    const std::string who = fmt::format("cutter {} ('{}')", i + 1, c.name);
    if (!(std::isfinite(c.diameter) && c.diameter > 0)) fail(fmt::format("{}: diameter must be > 0 (got {:g} m)", who, c.diameter));
    if (!(std::isfinite(c.radius) && c.radius >= 0)) fail(fmt::format("{}: radius must be >= 0 (got {:g} m)", who, c.radius));
    if (!std::isfinite(c.angle)) fail(fmt::format("{}: angle is not finite", who));
    if (!(std::isfinite(c.side_rake) && std::abs(c.side_rake) < 0.5 * std::numbers::pi - 1e-6)) {
      fail(fmt::format("{}: side rake must be within ±90° (got {:g} deg): the swept width T cos λ would vanish", who,
                       c.side_rake * 180 / std::numbers::pi));
    }
    if (!(std::isfinite(c.back_rake) && std::abs(c.back_rake) < 0.5 * std::numbers::pi)) {
      fail(fmt::format("{}: back rake must be within ±90°", who));
    }
    if (c.exposure && !(std::isfinite(*c.exposure) && *c.exposure > 0)) {
      fail(fmt::format("{}: exposure must be > 0 when given (got {:g} m)", who, *c.exposure));
    }
    const double outer = c.radius + 0.5 * c.swept_width();
    if (outer > bit_radius * (1.0 + 1e-9)) {
      fail(fmt::format("{}: its swept annulus reaches r = {:.4g} mm, outside the bit radius {:.4g} mm", who, outer * 1e3,
                       bit_radius * 1e3));
    }
  }
  for (std::size_t i = 0; i < cutters.size(); ++i) {
    for (std::size_t j = i + 1; j < cutters.size(); ++j) {
      const CutterDef &a = cutters[i], &b = cutters[j];
      const double dx = a.radius * std::cos(a.angle) - b.radius * std::cos(b.angle);
      const double dy = a.radius * std::sin(a.angle) - b.radius * std::sin(b.angle);
      const double limit = 0.25 * (a.diameter + b.diameter);
      if (std::hypot(dx, dy) < limit) {
        fail(fmt::format("cutters {} ('{}') and {} ('{}') overlap: their centres are {:.3g} mm apart on the bit face, "
                         "less than half their mean diameter ({:.3g} mm)",
                         i + 1, a.name, j + 1, b.name, std::hypot(dx, dy) * 1e3, limit * 1e3));
      }
    }
  }
}

}  // namespace drillsim::bit
