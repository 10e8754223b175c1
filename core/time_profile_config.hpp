#pragma once
// Reading a TimeProfile from a scene key. Accepted forms (docs/configuration.md, "Time profiles"):
//
//   force: 1 MN/m                                          constant
//   force: {mean: 1 MN/m, amplitude: 0.2, frequency: 300 Hz, phase: 0 deg}
//   force: {mean: 1 MN/m, terms: [{amplitude: 0.2, frequency: 300 Hz}, {amplitude: 0.05, frequency: 600 Hz}]}
//   force: {csv: profile.csv, unit: MN/m, time_column: 0, value_column: 1}     tabulated, times in s
//   force: {profile: run/results.h5, cutter: 17}           a drill run's per-cutter force (cutter numbers from 1)
//
// The per-cutter form reads /cutters/time_s and /cutters/force_N [M, nt]; a per-width quantity (N/m)
// divides by /cutters/width_m. All values are checked against `bounds` over the whole profile.
#include <optional>
#include <string>

#include "core/config.hpp"
#include "core/time_profile.hpp"

namespace drillsim {

TimeProfile read_time_profile(const Config& parent, const std::string& key, Quantity q,
                              std::optional<double> fallback = std::nullopt, Bounds bounds = {});

/// Reads a two-or-more-column CSV of numbers (comma, semicolon or whitespace separated; '#' comments;
/// an optional header line). Errors name the file and line.
TimeProfile read_profile_csv(const std::filesystem::path& file, int time_column, int value_column,
                             double value_factor);

}  // namespace drillsim
