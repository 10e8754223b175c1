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

ResidualStrength residual_strength(const UcsCurve& c, const UcsFigures& f) {
  ResidualStrength r;
  constexpr double kLargeStrain = 10.0;  // × the strain at half the peak: far past the elastic range
  constexpr double kWindowShare = 0.4;   // the last 40 % of the strain reached
  if (c.axial_strain.empty() || f.strain_at_half_peak <= 0) return r;
  const double end = c.axial_strain.back();
  if (end < kLargeStrain * f.strain_at_half_peak) return r;
  r.to_strain = end;
  r.from_strain = (1.0 - kWindowShare) * end;
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < c.axial_strain.size(); ++k) {
    if (c.axial_strain[k] < r.from_strain) continue;
    sum += c.axial_stress[k];
    ++n;
  }
  if (n == 0) return r;
  r.stress = sum / static_cast<double>(n);
  r.reached = true;
  return r;
}

}  // namespace drillsim::dem
