#include "cutter_dem/material/material_config.hpp"

#include "core/error.hpp"

namespace drillsim::dem {

Material read_material(const Config& c) {
  Material m;
  m.name = c.string("name", m.name);
  m.bulk_density = c.quantity("bulk_density", Quantity::Density, m.bulk_density, Bounds::positive());
  const Config k = c.child_or_empty("contact");
  m.contact_modulus = k.quantity("modulus", Quantity::Pressure, m.contact_modulus, Bounds::positive());
  m.contact_stiffness_ratio = k.number("stiffness_ratio", m.contact_stiffness_ratio, Bounds::positive());
  m.friction = k.number("friction", m.friction, Bounds::non_negative());
  m.rolling_friction = k.number("rolling_friction", m.rolling_friction, Bounds::closed(0.0, 1.0));
  const Config b = c.child_or_empty("bond");
  m.bond_modulus = b.quantity("modulus", Quantity::Pressure, m.bond_modulus, Bounds::positive());
  m.bond_stiffness_ratio = b.number("stiffness_ratio", m.bond_stiffness_ratio, Bounds::positive());
  m.bond_radius_multiplier = b.number("radius_multiplier", m.bond_radius_multiplier, Bounds{0.0, 1.0, true, false});
  m.tensile_strength_mean = b.quantity("tensile_strength_mean", Quantity::Pressure, m.tensile_strength_mean, Bounds::positive());
  m.tensile_strength_sd = b.quantity("tensile_strength_sd", Quantity::Pressure, m.tensile_strength_sd, Bounds::non_negative());
  m.shear_strength_mean = b.quantity("shear_strength_mean", Quantity::Pressure, m.shear_strength_mean, Bounds::positive());
  m.shear_strength_sd = b.quantity("shear_strength_sd", Quantity::Pressure, m.shear_strength_sd, Bounds::non_negative());
  m.bond_friction_angle = b.quantity("friction_angle", Quantity::Angle, 0.0, Bounds::closed(0.0, 1.5));
  m.broken_interface = b.string("after_break", "contact", {"contact", "interface"}) == "interface";
  // The faces' keys only with `after_break: interface` (elsewhere they are unknown keys, not ignored ones).
  if (m.broken_interface) {
    m.interface_friction = b.number("interface_friction", m.friction, Bounds::non_negative());
    m.interface_opening_limit = b.number("interface_opening_limit", m.interface_opening_limit, Bounds{0.0, 1.0, true, false});
    m.slit_fraction = b.number("slit_fraction", m.slit_fraction, Bounds{0.0, 1.0, false, true});
  }
  const Config g = c.child_or_empty("grains");
  m.radius_min = g.quantity("radius_min", Quantity::Length, m.radius_min, Bounds::positive());
  m.radius_ratio = g.number("radius_ratio", m.radius_ratio, Bounds::at_least(1.0));
  m.radius_distribution = g.string("distribution", m.radius_distribution, {"uniform", "normal"});
  // Read only when the block is there: a material without it resolves as before (no inactive keys).
  if (c.has("grain_crushing")) {
    const Config gc = c.child_or_empty("grain_crushing");
    m.crushing.strength = gc.quantity("strength", Quantity::Pressure, 0.0, Bounds::non_negative());
    m.crushing.weibull_modulus = gc.number("weibull_modulus", 0.0, Bounds::non_negative());
    m.crushing.reference_radius = gc.quantity("reference_radius", Quantity::Length, m.radius_min, Bounds::positive());
    m.crushing.generations = static_cast<int>(gc.integer("generations", 1, Bounds::closed(1, 3)));
    m.crushing.check_interval_steps = gc.integer("check_interval_steps", 10, Bounds::closed(1, 1000));
  }
  m.seed = static_cast<std::uint64_t>(c.integer("seed", 1, Bounds::non_negative()));
  try {
    m.validate();
  } catch (const InputError& e) {
    c.fail("", e.what());
  }
  return m;
}

}  // namespace drillsim::dem
