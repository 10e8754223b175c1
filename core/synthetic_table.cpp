#include "core/synthetic_table.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/hash.hpp"

namespace drillsim {

double SyntheticCutterLaw::specific_energy(double v, double p) const {
  double e = intrinsic_specific_energy_Pa + bhp_coefficient * p;
  if (speed_exponent != 0.0) e *= std::pow(v / reference_speed_m_per_s, speed_exponent);
  return e;
}

double SyntheticCutterLaw::cut_depth(double f, double v, double p) const {
  const double e = specific_energy(v, p);
  if (force_exponent == 1.0) return f / (force_ratio_zeta * e);
  return reference_force_N_per_m / (force_ratio_zeta * e) * std::pow(f / reference_force_N_per_m, force_exponent);
}

double SyntheticCutterLaw::horizontal_force(double f, double v, double p) const {
  return specific_energy(v, p) * cut_depth(f, v, p);
}

void SyntheticCutterLaw::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw InputError(fmt::format("synthetic cutter law: {}", what));
  };
  need(intrinsic_specific_energy_Pa > 0, "intrinsic_specific_energy must be > 0");
  need(force_ratio_zeta > 0, "zeta must be > 0");
  need(bhp_coefficient >= 0, "bhp_coefficient must be >= 0");
  need(reference_speed_m_per_s > 0, "reference_speed must be > 0");
  need(force_exponent > 0, "force_exponent must be > 0");
  need(reference_force_N_per_m > 0, "reference_force must be > 0");
  need(relative_spread >= 0, "relative_spread must be >= 0");
}

std::string SyntheticCutterLaw::recipe_yaml() const {
  return fmt::format(
      "synthetic_law: \"d = F_ref/(zeta*eps)*(F/F_ref)^n, h = eps*d, eps = (eps0 + k_P*BHP)*(V/V_ref)^beta\"\n"
      "intrinsic_specific_energy_Pa: {}\nzeta: {}\nbhp_coefficient: {}\nspeed_exponent: {}\n"
      "reference_speed_m_per_s: {}\nforce_exponent: {}\nreference_force_N_per_m: {}\n"
      "relative_spread: {}\n",
      intrinsic_specific_energy_Pa, force_ratio_zeta, bhp_coefficient, speed_exponent, reference_speed_m_per_s,
      force_exponent, reference_force_N_per_m, relative_spread);
}

SurrogateTable make_synthetic_table(const SyntheticTableSpec& spec) {
  spec.law.validate();
  SurrogateTable t(spec.axes);
  const std::size_t fa = *t.axis_index(table_axis::force);
  const std::size_t va = *t.axis_index(table_axis::speed);
  const auto pa = t.axis_index(table_axis::bhp);
  for (std::size_t flat = 0; flat < t.case_count(); ++flat) {
    const auto g = t.grid_index(flat);
    const double f = t.axes()[fa].values[g[fa]];
    const double v = t.axes()[va].values[g[va]];
    const double p = pa ? t.axes()[*pa].values[g[*pa]] : 0.0;
    CaseValues cv;
    cv.cut_depth_m = spec.law.cut_depth(f, v, p);
    cv.horizontal_force_N_per_m = spec.law.horizontal_force(f, v, p);
    cv.cut_depth_std_m = spec.law.relative_spread * cv.cut_depth_m;
    cv.horizontal_force_std_N_per_m = spec.law.relative_spread * cv.horizontal_force_N_per_m;
    t.set_case(flat, cv, TableCase{});
  }
  for (std::size_t flat : spec.failed_cases) {
    TableCase c;
    c.failure_reason = "marked failed on purpose (synthetic table for tests)";
    t.set_failed(flat, c);
  }
  std::string grid;
  for (const auto& a : t.axes()) {
    grid += fmt::format("  {}: [", a.name);
    for (std::size_t i = 0; i < a.size(); ++i) grid += fmt::format("{}{}", i ? ", " : "", a.values[i]);
    grid += "]\n";
  }
  t.recipe = fmt::format("kind: synthetic\nname: {}\n{}grid:\n{}", spec.name, spec.law.recipe_yaml(), grid);
  t.recipe_hash = recipe_hash(t.recipe);
  return t;
}

}  // namespace drillsim
