#include "core/grid_config.hpp"

#include <cmath>

#include <fmt/format.h>

namespace drillsim {

std::vector<double> make_grid(double from, double to, int points, bool log_spacing) {
  std::vector<double> g(static_cast<std::size_t>(points));
  if (points == 1) return {from};
  for (int i = 0; i < points; ++i) {
    const double s = static_cast<double>(i) / (points - 1);
    g[static_cast<std::size_t>(i)] = log_spacing ? from * std::pow(to / from, s) : from + s * (to - from);
  }
  g.front() = from;
  g.back() = to;  // exact ends whatever the rounding
  return g;
}

std::vector<double> read_grid(const Config& c, const std::string& key, Quantity q, Bounds bounds, double bare_factor,
                              bool allow_any_order, const GridPointPresets* presets) {
  std::vector<double> g;
  if (c.kind(key) == "map") {
    const Config r = c.child(key);
    const double from = r.quantity("from", q, std::nullopt, bounds, bare_factor);
    const double to = r.quantity("to", q, std::nullopt, bounds, bare_factor);
    long points = 0;
    const std::string named = r.has("points") && r.kind("points") == "scalar" ? r.string("points") : std::string();
    const bool is_preset = named == "coarse" || named == "default" || named == "fine";
    if (is_preset && !presets)
      r.fail("points", fmt::format("'{}' names a preset, which only a table made from scratches offers on its force "
                                   "axis (grid.force beside grid.depth: those points cost no DEM run); give a number",
                                   named));
    if (is_preset)
      points = named == "coarse" ? presets->coarse : named == "fine" ? presets->fine : presets->standard;
    else
      points = r.integer("points", std::nullopt, Bounds::at_least(1));
    const std::string spacing = r.string("spacing", "linear", {"linear", "log"});
    if (points > 1 && !(to > from)) r.fail("to", fmt::format("must be above 'from' ({:g})", from));
    if (spacing == "log" && !(from > 0)) r.fail("from", "must be > 0 for log spacing");
    g = make_grid(from, to, static_cast<int>(points), spacing == "log");
  } else {
    g = c.quantity_list(key, q, std::nullopt, bounds, bare_factor);
    if (g.empty()) c.fail(key, "needs at least one value");
    if (!allow_any_order) {
      for (std::size_t i = 1; i < g.size(); ++i) {
        if (!(g[i] > g[i - 1])) c.fail(key, fmt::format("values must be strictly increasing (entry {})", i));
      }
    }
  }
  return g;
}

}  // namespace drillsim
