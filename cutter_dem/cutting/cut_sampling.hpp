#pragma once
// Whether the cut's time series can show its loads' oscillations (../shared/design/fidelity.md,
// "Numerical stability at the extremes": a frequency so high that one period spans only a few
// output samples is warned, not refused — the DEM itself still resolves it, since cut_setup.cpp
// refuses periods under 20 timesteps; only the recorded series, and what is read from them, alias).
#include <string>
#include <vector>

#include "cutter_dem/cutting/cut_setup.hpp"

namespace drillsim::dem::cutting {

/// Fewer samples per period than this and a sampled sine no longer shows its shape (2 is Nyquist's
/// bound, below which it aliases to a slower one; 8 draws it recognisably).
inline constexpr double kMinSamplesPerPeriod = 8.0;

/// One warning per sine profile (force, speed, pressure, a scratch's depth) whose shortest period spans fewer than
/// kMinSamplesPerPeriod output intervals, naming the key and the interval that would resolve it.
std::vector<std::string> undersampled_profiles(const CutSetup& s);

}  // namespace drillsim::dem::cutting
