#include "cutter_dem/ucs/ucs_analysis.hpp"

#include <algorithm>

namespace drillsim::dem {

UcsFigures analyse_ucs_curve(const UcsCurve& c) {
  UcsFigures f;
  if (c.axial_stress.empty()) return f;
  const auto it = std::max_element(c.axial_stress.begin(), c.axial_stress.end());
  f.peak_index = static_cast<std::size_t>(it - c.axial_stress.begin());
  f.ucs = *it;
  f.strain_at_peak = c.axial_strain[f.peak_index];
  const double half = 0.5 * f.ucs;
  for (std::size_t k = 1; k <= f.peak_index; ++k) {
    if (c.axial_stress[k] < half) continue;
    // interpolate between k-1 and k
    const double s0 = c.axial_stress[k - 1], s1 = c.axial_stress[k];
    const double a = s1 > s0 ? (half - s0) / (s1 - s0) : 1.0;
    const double ea = c.axial_strain[k - 1] + a * (c.axial_strain[k] - c.axial_strain[k - 1]);
    const double el = c.lateral_strain[k - 1] + a * (c.lateral_strain[k] - c.lateral_strain[k - 1]);
    f.strain_at_half_peak = ea;
    if (ea > 0) {
      f.youngs_modulus = half / ea;
      f.poisson_ratio = el / ea;
    }
    break;
  }
  return f;
}

}  // namespace drillsim::dem
