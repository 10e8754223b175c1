#include "core/synthetic_table_config.hpp"

#include "core/grid_config.hpp"

namespace drillsim {

SyntheticTableSpec read_synthetic_table_spec(const Config& c) {
  SyntheticTableSpec s;
  s.name = c.string("name", "synthetic");
  const Config law = c.child_or_empty("law");
  SyntheticCutterLaw& l = s.law;
  l.intrinsic_specific_energy_Pa =
      law.quantity("intrinsic_specific_energy", Quantity::Pressure, l.intrinsic_specific_energy_Pa, Bounds::positive());
  l.force_ratio_zeta = law.number("zeta", l.force_ratio_zeta, Bounds::positive());
  l.bhp_coefficient = law.number("bhp_coefficient", l.bhp_coefficient, Bounds::non_negative());
  l.speed_exponent = law.number("speed_exponent", l.speed_exponent, Bounds::closed(-1.0, 1.0));
  l.reference_speed_m_per_s = law.quantity("reference_speed", Quantity::Speed, l.reference_speed_m_per_s, Bounds::positive());
  l.force_exponent = law.number("force_exponent", l.force_exponent, Bounds::closed(0.2, 5.0));
  l.reference_force_N_per_m =
      law.quantity("reference_force", Quantity::ForcePerLength, l.reference_force_N_per_m, Bounds::positive());
  l.relative_spread = law.number("relative_spread", l.relative_spread, Bounds::fraction());
  const Config axes = c.child("axes");
  s.axes.push_back({table_axis::force, read_grid(axes, "force", Quantity::ForcePerLength, Bounds::non_negative())});
  s.axes.push_back({table_axis::speed, read_grid(axes, "speed", Quantity::Speed, Bounds::positive())});
  if (axes.has("bhp")) s.axes.push_back({table_axis::bhp, read_grid(axes, "bhp", Quantity::Pressure, Bounds::non_negative())});
  return s;
}

}  // namespace drillsim
