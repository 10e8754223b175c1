#include "cutter_dem/cutting/cut_config_auto_size.hpp"

#include <algorithm>
#include <cmath>

namespace drillsim::dem::cutting {

double expected_cut_depth(const CutSetup& s, double force_N_per_m) {
  if (s.control == CutControl::Depth)  // the deepest the tip goes
    return s.depth_varies() ? std::max(s.depth_of_cut, s.depth_profile.upper_bound()) : s.depth_of_cut;
  return force_N_per_m / (kAutoSizeDragRatio * s.material.tensile_strength_mean);
}

SpecimenBox auto_specimen_box(const CutSetup& s, const AutoSpecimenSize& a, double force_N_per_m,
                              double speed_m_per_s) {
  const double r_max = s.material.radius_min * s.material.radius_ratio;
  const double d = expected_cut_depth(s, force_N_per_m);
  const double travel = s.stop.cut_length > 0 ? s.stop.cut_length : speed_m_per_s * s.stop.duration;
  const auto mm_up = [](double x) { return std::ceil(x * 1e3 - 1e-9) * 1e-3; };
  SpecimenBox b = s.specimen;
  b.depth = mm_up(std::max(auto_depth_multiple(s, a) * d, a.min_depth > 0 ? a.min_depth : 10 * r_max));
  b.length = mm_up(std::max({a.length_multiple * d, a.min_length > 0 ? a.min_length : 40 * r_max,
                             s.start_offset + cutter_front_reach(s.cutter) + travel + 6 * r_max}));
  return b;
}

}  // namespace drillsim::dem::cutting
