#pragma once
// Reading E, ν and UCS from a stress–strain curve (pure functions).
//   UCS = max σ_axial;  E = σ₅₀/ε_a,₅₀ (secant at half the peak, on the rising branch);
//   ν = ε_l,₅₀/ε_a,₅₀ (lateral expansion over axial shortening, same point).
#include <vector>

namespace drillsim::dem {

struct UcsCurve {
  std::vector<double> time, axial_strain, lateral_strain, axial_stress, lateral_stress;  // s, -, -, Pa, Pa
  std::vector<long> cracks_tensile, cracks_shear;
};

struct UcsFigures {
  double ucs = 0, youngs_modulus = 0, poisson_ratio = 0;  // Pa, Pa, -
  double strain_at_peak = 0, strain_at_half_peak = 0;
  std::size_t peak_index = 0;
};

UcsFigures analyse_ucs_curve(const UcsCurve& c);

}  // namespace drillsim::dem
