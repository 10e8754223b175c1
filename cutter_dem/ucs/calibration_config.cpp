#include "cutter_dem/ucs/calibration_config.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace drillsim::dem {

CalibrationScene read_calibration_scene(const Config& root) {
  CalibrationScene c;
  c.ucs = read_ucs_scene(root);
  const Config t = root.child_or_empty("targets");
  c.targets.youngs_modulus = t.quantity("youngs_modulus", Quantity::Pressure, 76e9, Bounds::positive());
  c.targets.poisson_ratio = t.number("poisson_ratio", 0.29, Bounds{0.0, 0.5, true, true});
  c.targets.ucs = t.quantity("ucs", Quantity::Pressure, 100e6, Bounds::positive());
  c.targets.tolerance = t.number("tolerance", 0.03, Bounds{0.0, 0.5, true, false});
  c.targets.max_iterations = static_cast<int>(t.integer("max_iterations", 8, Bounds::closed(1, 50)));
  c.targets.realisations = static_cast<int>(t.integer("realisations", 1, Bounds::closed(1, 20)));
  return c;
}

void fill_calibration_summary(Summary& s, const CalibrationResult& r, const CalibrationTargets& t) {
  const Material& m = r.material;
  s.set("calibration_converged", r.converged);
  s.set("calibration_iterations", r.steps.size());
  s.set("calibration_realisations", static_cast<std::int64_t>(t.realisations));
  s.set("target_youngs_modulus_Pa", t.youngs_modulus);
  s.set("target_poisson_ratio", t.poisson_ratio);
  s.set("target_ucs_Pa", t.ucs);
  const CalibrationStep& last = r.steps.back();
  s.set("modulus_factor", last.modulus_factor);
  s.set("strength_factor", last.strength_factor);
  s.set("stiffness_ratio_factor", last.stiffness_ratio_factor);
  s.set("found_contact_modulus_Pa", m.contact_modulus);
  s.set("found_bond_modulus_Pa", m.bond_modulus);
  s.set("found_contact_stiffness_ratio", m.contact_stiffness_ratio);
  s.set("found_bond_stiffness_ratio", m.bond_stiffness_ratio);
  s.set("found_tensile_strength_mean_Pa", m.tensile_strength_mean);
  s.set("found_tensile_strength_sd_Pa", m.tensile_strength_sd);
  s.set("found_shear_strength_mean_Pa", m.shear_strength_mean);
  s.set("found_shear_strength_sd_Pa", m.shear_strength_sd);
  // the figures matched (means over the realisations) and their spread
  const auto& per = last.per_realisation;
  auto spread = [&](double UcsFigures::*f) {
    double lo = 1e300, hi = -1e300;
    for (const UcsFigures& x : per) { lo = std::min(lo, x.*f); hi = std::max(hi, x.*f); }
    return hi - lo;
  };
  s.set("calibrated_mean_youngs_modulus_Pa", last.figures.youngs_modulus);
  s.set("calibrated_mean_poisson_ratio", last.figures.poisson_ratio);
  s.set("calibrated_mean_ucs_Pa", last.figures.ucs);
  s.set("calibrated_range_youngs_modulus_Pa", spread(&UcsFigures::youngs_modulus));
  s.set("calibrated_range_poisson_ratio", spread(&UcsFigures::poisson_ratio));
  s.set("calibrated_range_ucs_Pa", spread(&UcsFigures::ucs));
}

std::string material_yaml(const Material& m) {
  std::string text = fmt::format(
      "# calibrated by drillsim `scene: calibrate` (moduli, strengths and stiffness ratios scaled)\n"
      "name: {}_calibrated\nbulk_density: {} kg/m3\ncontact:\n  modulus: {:.6g} GPa\n  stiffness_ratio: {:.6g}\n"
      "  friction: {}\n  rolling_friction: {}\nbond:\n  modulus: {:.6g} GPa\n  stiffness_ratio: {:.6g}\n  radius_multiplier: {}\n"
      "  tensile_strength_mean: {:.6g} MPa\n  tensile_strength_sd: {:.6g} MPa\n  shear_strength_mean: {:.6g} MPa\n"
      "  shear_strength_sd: {:.6g} MPa\n  friction_angle: {:.6g} deg\ngrains:\n  radius_min: {:.6g} mm\n"
      "  radius_ratio: {}\n  distribution: {}\nseed: {}\n",
      m.name, m.bulk_density, m.contact_modulus / 1e9, m.contact_stiffness_ratio, m.friction, m.rolling_friction,
      m.bond_modulus / 1e9,
      m.bond_stiffness_ratio, m.bond_radius_multiplier, m.tensile_strength_mean / 1e6, m.tensile_strength_sd / 1e6,
      m.shear_strength_mean / 1e6, m.shear_strength_sd / 1e6, m.bond_friction_angle * 180.0 / M_PI,
      m.radius_min * 1e3, m.radius_ratio, m.radius_distribution, m.seed);
  // A broken bond's faces: handed on as read (the calibration scales strengths and moduli, not these).
  if (m.broken_interface) {
    text.insert(text.find("grains:\n"), fmt::format("  after_break: interface\n  interface_friction: {}\n  interface_opening_limit: {}\n"
                                                    "  slit_fraction: {}\n",
                                                    m.interface_friction, m.interface_opening_limit, m.slit_fraction));
  }
  // Crushable grains are the grains' own strength, which genesis and the UCS test never load (they keep whole
  // grains): the calibration does not scale it and hands it on as it was read.
  if (m.crushing.enabled())
    text += fmt::format("grain_crushing:\n  strength: {:.6g} MPa\n  weibull_modulus: {}\n  reference_radius: {:.6g} mm\n"
                        "  generations: {}\n  check_interval_steps: {}\n",
                        m.crushing.strength / 1e6, m.crushing.weibull_modulus, m.crushing.reference_radius * 1e3,
                        m.crushing.generations, m.crushing.check_interval_steps);
  return text;
}

}  // namespace drillsim::dem
