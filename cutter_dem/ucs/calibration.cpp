#include "cutter_dem/ucs/calibration.hpp"

#include <algorithm>
#include <cmath>

namespace drillsim::dem {

Material scaled_material(const Material& base, double a, double b, double c) {
  Material m = base;
  m.contact_modulus *= a;
  m.bond_modulus *= a;
  m.tensile_strength_mean *= b;
  m.tensile_strength_sd *= b;
  m.shear_strength_mean *= b;
  m.shear_strength_sd *= b;
  m.contact_stiffness_ratio *= c;
  m.bond_stiffness_ratio *= c;
  return m;
}

CalibrationResult calibrate(const Specimen& specimen, const Material& start, const UcsSettings& test,
                            const CalibrationTargets& t, const std::function<void(int, const CalibrationStep&)>& on_step) {
  CalibrationResult res;
  CalibrationStep step;
  for (int it = 0; it < t.max_iterations; ++it) {
    const Material m = scaled_material(start, step.modulus_factor, step.strength_factor, step.stiffness_ratio_factor);
    res.last = run_ucs_test(specimen, m, test);
    step.figures = res.last.figures;
    res.steps.push_back(step);
    res.material = m;
    if (on_step) on_step(it, step);
    const UcsFigures& f = step.figures;
    const bool ok = std::fabs(f.youngs_modulus / t.youngs_modulus - 1) < t.tolerance &&
                    std::fabs(f.poisson_ratio / t.poisson_ratio - 1) < t.tolerance &&
                    std::fabs(f.ucs / t.ucs - 1) < t.tolerance;
    if (ok) {
      res.converged = true;
      break;
    }
    if (!(f.youngs_modulus > 0 && f.ucs > 0 && f.poisson_ratio > 0)) break;  // nothing to scale from
    CalibrationStep next = step;
    next.modulus_factor *= t.youngs_modulus / f.youngs_modulus;
    next.strength_factor *= t.ucs / f.ucs;
    // ν against log κ: secant through the last two steps when they differ, else a first guess
    // ν ∝ κ^0.5 (from the trend of bonded disk assemblies).
    double slope = 0.5 * f.poisson_ratio;  // dν/dlnκ
    if (res.steps.size() >= 2) {
      const CalibrationStep& p = res.steps[res.steps.size() - 2];
      const double dl = std::log(step.stiffness_ratio_factor / p.stiffness_ratio_factor);
      const double dn = f.poisson_ratio - p.figures.poisson_ratio;
      if (std::fabs(dl) > 1e-6 && dn / dl > 0.01) slope = dn / dl;
    }
    const double dln = std::clamp((t.poisson_ratio - f.poisson_ratio) / slope, -0.7, 0.7);
    // keep 1 <= k_n/k_s <= 10 (below 1 the shear spring would be stiffer than the normal one)
    const double k0 = start.contact_stiffness_ratio;
    next.stiffness_ratio_factor = std::clamp(step.stiffness_ratio_factor * std::exp(dln), 1.0 / k0, 10.0 / k0);
    step = next;
  }
  return res;
}

}  // namespace drillsim::dem
