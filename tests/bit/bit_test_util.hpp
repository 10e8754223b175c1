#pragma once
// Shared pieces for the bit model tests: synthetic tables from a stated law, and small layouts
// whose answers follow in closed form.
#include <cmath>
#include <numbers>
#include <vector>

#include "bit_model/bit_layout.hpp"
#include "bit_model/bit_model.hpp"
#include "core/grid_config.hpp"
#include "core/synthetic_table.hpp"

namespace bit_test {
using namespace drillsim;
using namespace drillsim::bit;

inline constexpr double eps0 = 100e6;  // Pa, intrinsic specific energy of the test law
inline constexpr double zeta = 0.6;    // vertical / horizontal force

/// The linear law d = F / (ζ ε), h = F / ζ, on a grid that starts at F = 0 (multilinear is exact).
inline SurrogateTable linear_table(double bhp_coefficient = 0.0, std::vector<double> bhp = {0.0, 20e6, 40e6}) {
  SyntheticTableSpec s;
  s.law.intrinsic_specific_energy_Pa = eps0;
  s.law.force_ratio_zeta = zeta;
  s.law.bhp_coefficient = bhp_coefficient;
  s.axes = {{table_axis::force, make_grid(0.0, 2e6, 11, false)},
            {table_axis::speed, {0.05, 0.5, 1.0, 2.0, 4.0}},
            {table_axis::bhp, bhp}};
  s.name = "linear test law";
  return make_synthetic_table(s);
}

/// A non-linear law (depth ∝ F^1.4, weak speed effect, BHP effect) on a log force grid.
inline SurrogateTable nonlinear_table() {
  SyntheticTableSpec s;
  s.law.force_exponent = 1.4;
  s.law.reference_force_N_per_m = 5e5;
  s.law.speed_exponent = 0.05;
  s.law.bhp_coefficient = 2.0;
  s.law.relative_spread = 0.02;
  s.axes = {{table_axis::force, make_grid(1e4, 3e6, 14, true)},
            {table_axis::speed, {0.05, 0.2, 0.5, 1.0, 2.0, 4.0}},
            {table_axis::bhp, {0.0, 10e6, 20e6, 40e6}}};
  s.name = "non-linear test law";
  return make_synthetic_table(s);
}

inline std::vector<TableSpec> one_table(SurrogateTable t) {
  std::vector<TableSpec> v;
  v.push_back({std::move(t), std::nullopt});
  return v;
}

/// n identical cutters on one radius, evenly spaced in angle from `first_angle`.
inline BitLayout ring_of_cutters(int n, double radius, double diameter, double bit_radius, double first_angle = 0.0,
                                 double side_rake = 0.0) {
  BitLayout b;
  b.name = "ring";
  b.bit_radius = bit_radius;
  for (int i = 0; i < n; ++i) {
    CutterDef c;
    c.radius = radius;
    c.angle = first_angle + 2.0 * std::numbers::pi * i / n;
    c.diameter = diameter;
    c.side_rake = side_rake;
    c.back_rake = 20.0 * std::numbers::pi / 180.0;
    c.blade = i + 1;
    b.cutters.push_back(c);
  }
  b.name_cutters();
  return b;
}

/// Cutters of width w tiling [0, R] without gap or overlap (centres at w/2, 3w/2, ...), `passes`
/// times over at different angles: every ring is swept exactly `passes` times per revolution.
inline BitLayout tiled_face(int per_pass, double w, int passes) {
  BitLayout b;
  b.name = "tiled";
  b.bit_radius = per_pass * w;
  for (int p = 0; p < passes; ++p) {
    for (int i = 0; i < per_pass; ++i) {
      CutterDef c;
      c.radius = (i + 0.5) * w;
      c.angle = 2.0 * std::numbers::pi * (p + 0.37 * i) / passes;
      c.diameter = w;
      c.blade = p + 1;
      b.cutters.push_back(c);
    }
  }
  b.name_cutters();
  return b;
}

}  // namespace bit_test
