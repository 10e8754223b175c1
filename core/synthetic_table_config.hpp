#pragma once
// YAML -> SyntheticTableSpec (the `synthetic_table` scene and tests). Keys:
//   name: synthetic_carthage
//   law: {intrinsic_specific_energy: 120 MPa, zeta: 0.6, bhp_coefficient: 2, speed_exponent: 0,
//         reference_speed: 1 m/s, force_exponent: 1, reference_force: 1 MN/m, relative_spread: 0}
//   axes: {force: <grid>, speed: <grid>, bhp: <grid>}     (grids as in grid_config.hpp)
#include "core/config.hpp"
#include "core/synthetic_table.hpp"

namespace drillsim {
SyntheticTableSpec read_synthetic_table_spec(const Config& c);
}  // namespace drillsim
