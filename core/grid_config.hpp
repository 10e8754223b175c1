#pragma once
// Reading a grid of values (a table axis, a sweep of WOB or RPM) from a config key, at the edge.
// The key holds either a single value, a list of values ("[10 kN, 20 kN, 40 kN]"), or a range map
//   {from: 10 kN, to: 200 kN, points: 12, spacing: log}     (spacing: linear (default) or log)
// The result is strictly increasing unless `allow_any_order` (a sweep may list values in the order
// the user wants them run).
#include <string>
#include <vector>

#include "core/config.hpp"

namespace drillsim {

/// Named point counts a range map's `points` may take instead of a number (`points: default`), where the
/// caller offers them (a scratch table's force axis, whose points cost no DEM run; decision 114).
struct GridPointPresets {
  long coarse = 0, standard = 0, fine = 0;  // the counts of `coarse`, `default`, `fine`
};

std::vector<double> read_grid(const Config& c, const std::string& key, Quantity q, Bounds bounds = {},
                              double bare_factor = 1.0, bool allow_any_order = false,
                              const GridPointPresets* presets = nullptr);

/// `points` values from `from` to `to` inclusive, evenly spaced (linear) or evenly spaced in log.
std::vector<double> make_grid(double from, double to, int points, bool log_spacing);

}  // namespace drillsim
