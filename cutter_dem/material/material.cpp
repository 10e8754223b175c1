#include "cutter_dem/material/material.hpp"

#include "core/error.hpp"

namespace drillsim::dem {

void Material::validate() const {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("material: " + what);
  };
  need(bulk_density > 0, "bulk_density must be > 0");
  need(contact_modulus > 0 && bond_modulus >= 0, "moduli must be positive");
  need(contact_stiffness_ratio > 0 && bond_stiffness_ratio > 0, "stiffness ratios must be > 0");
  need(friction >= 0, "friction must be >= 0");
  need(rolling_friction >= 0 && rolling_friction <= 1, "rolling_friction must be in [0, 1]");
  need(bond_radius_multiplier > 0 && bond_radius_multiplier <= 1.0, "bond_radius_multiplier must be in (0, 1]");
  need(tensile_strength_mean > 0 && shear_strength_mean > 0, "bond strengths must be > 0");
  need(tensile_strength_sd >= 0 && shear_strength_sd >= 0, "strength standard deviations must be >= 0");
  need(radius_min > 0, "radius_min must be > 0");
  need(radius_ratio >= 1.0, "radius_ratio must be >= 1");
  need(radius_distribution == "uniform" || radius_distribution == "normal",
       "radius_distribution must be uniform or normal");
}

}  // namespace drillsim::dem
