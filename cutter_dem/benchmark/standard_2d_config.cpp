#include "cutter_dem/benchmark/standard_2d_config.hpp"

namespace drillsim::dem {

Standard2dRun read_standard_2d_run(const Config& root) {
  Standard2dRun r;
  r.packing = root.path("packing");
  r.steps = root.integer("steps", 10000, Bounds::at_least(1));
  const Config c = root.child_or_empty("contact");
  Standard2dParameters& p = r.parameters;
  p.density = c.quantity("density", Quantity::Density, 2620.0, Bounds::positive());
  p.kn = c.quantity("normal_stiffness", Quantity::ForcePerLength, 1e8, Bounds::positive());
  p.stiffness_ratio = c.number("stiffness_ratio", 3.8, Bounds::positive());
  p.friction = c.number("friction", 0.5, Bounds::non_negative());
  p.restitution = c.number("restitution", 0.5, Bounds{0.0, 1.0, true, false});
  p.box_width = root.quantity("box_width", Quantity::Length, 0.3, Bounds::positive());
  p.gravity = root.quantity("gravity", Quantity::Acceleration, 9.81, Bounds::non_negative());
  p.timestep_factor = root.number("timestep_factor", 0.2, Bounds::positive());
  p.skin = root.quantity("skin", Quantity::Length, 0.0, Bounds::non_negative());
  return r;
}

}  // namespace drillsim::dem
