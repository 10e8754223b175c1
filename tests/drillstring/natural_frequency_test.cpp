// The lumped chain's natural frequencies converge to those of a uniform fixed-free rod,
//   f_m = (2m − 1) c / (4L),  c = sqrt(E/ρ) axially, sqrt(G/ρ) in torsion,
// with an error that falls as 1/n² (lumped masses), and are already within 0.1 % for the first
// three modes at 100 elements (the resolution of the shipped field string: 25 m pipe elements).
#include <gtest/gtest.h>

#include <cmath>

#include "drill_test_support.hpp"
#include "drillstring/lumped_chain.hpp"

using namespace drill_test;

namespace {
double exact(double c, double L, int m) { return (2.0 * m - 1.0) * c / (4.0 * L); }

double worst_error(Motion motion, int elements, int modes) {
  const double L = 2500.0;
  const StringDefinition d = uniform_string(L, 0.127, 0.1086, elements);
  const LumpedChain c = build_chain(d, 1.0);
  const auto f = natural_frequencies(c, motion, INFINITY, 0.0, modes);
  const Section& s = d.sections[0];
  const double wave = std::sqrt((motion == Motion::Axial ? s.young_modulus : s.shear_modulus) / s.density);
  double worst = 0.0;
  for (int m = 1; m <= modes; ++m) worst = std::max(worst, std::abs(f[m - 1] / exact(wave, L, m) - 1.0));
  return worst;
}
}  // namespace

TEST(FixedFreeRodFrequencies, AxialConvergeAsOneOverNSquared) {
  const double e25 = worst_error(Motion::Axial, 25, 3);
  const double e50 = worst_error(Motion::Axial, 50, 3);
  const double e100 = worst_error(Motion::Axial, 100, 3);
  EXPECT_LT(e100, 1e-3) << "100 elements (25 m): first three modes within 0.1 %";
  EXPECT_NEAR(e25 / e50, 4.0, 0.3);
  EXPECT_NEAR(e50 / e100, 4.0, 0.3);
  RecordProperty("axial_error_100_elements", std::to_string(e100));
}

TEST(FixedFreeRodFrequencies, TorsionalConvergeAsOneOverNSquared) {
  const double e25 = worst_error(Motion::Torsional, 25, 3);
  const double e100 = worst_error(Motion::Torsional, 100, 3);
  EXPECT_LT(e100, 1e-3);
  EXPECT_NEAR(e25 / e100, 16.0, 1.5);
}

TEST(FixedFreeRodFrequencies, OneElementIsTheLumpedOscillator) {
  // One element: mass ρAL/2 at the free end on a spring EA/L: f = sqrt(2) c / (2π L).
  const StringDefinition d = uniform_string(100.0, 0.2, 0.05, 1);
  const LumpedChain c = build_chain(d, 1.0);
  const auto f = natural_frequencies(c, Motion::Axial, INFINITY, 0.0, 1);
  const double wave = std::sqrt(210e9 / 7850.0);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0], std::sqrt(2.0) * wave / (2.0 * M_PI * 100.0), 1e-9 * f[0]);
}
