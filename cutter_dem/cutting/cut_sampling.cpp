#include "cutter_dem/cutting/cut_sampling.hpp"

#include <fmt/format.h>

#include <cmath>

namespace drillsim::dem::cutting {

std::vector<std::string> undersampled_profiles(const CutSetup& s) {
  std::vector<std::string> out;
  for (const auto& [key, p] : s.load_profiles()) {
    if (p->kind() != TimeProfile::Kind::Sines) continue;  // a table's spacing is not a period
    const double period = p->shortest_period();
    if (!std::isfinite(period) || !(s.output_interval > 0)) continue;
    const double samples = period / s.output_interval;
    if (samples >= kMinSamplesPerPeriod) continue;
    out.push_back(fmt::format(
        "{}: the profile {} has a period of {:.3g} s, only {:.1f} output samples of {:.3g} s (numerics.output_interval){}: "
        "the time series cannot show the oscillation (the DEM still follows it); set numerics.output_interval to "
        "{:.2g} s or less to draw it",
        key, p->describe(), period, samples, s.output_interval, samples < 2 ? ", below Nyquist's 2: it aliases" : "",
        period / 10.0));
  }
  return out;
}

}  // namespace drillsim::dem::cutting
