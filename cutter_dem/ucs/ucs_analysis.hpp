#pragma once
// Reading E, ν and UCS from a stress–strain curve (pure functions).
//   UCS = max σ_axial;  E = σ₅₀/ε_a,₅₀ (secant at half the peak, on the rising branch);
//   ν = ε_l,₅₀/ε_a,₅₀ (lateral expansion over axial shortening, same point).
//   residual strength = mean σ_axial over the last 40 % of the strain reached, once the test has
//   gone on to at least 10× the strain at half the peak (a biaxial test run to large strain). A
//   rock that softens reads its broken state there; one that hardens to the end reads its peak.
#include <cstddef>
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

/// What the specimen carries long after its peak: the stress a cut, which drives the rock through its
/// peak to large strain, works against (docs/cutting.md, "The resolved cut works against the broken
/// rock's strength"). `reached` is false when the curve stops before 10× the strain at half the peak.
struct ResidualStrength {
  bool reached = false;
  double stress = 0;                      // Pa, mean σ_axial over [from_strain, to_strain]
  double from_strain = 0, to_strain = 0;  // axial strain window, -
};

/// The residual strength of `c` (stresses as recorded: σ_axial, not the deviator).
ResidualStrength residual_strength(const UcsCurve& c, const UcsFigures& f);

}  // namespace drillsim::dem
