// A load oscillating so fast that one period spans only a few output samples is warned, not refused
// (../shared/design/fidelity.md, "Numerical stability at the extremes"; cut_sampling.hpp): below
// 8 samples per period the series cannot draw it, below 2 it aliases. Constants and tabulated
// profiles (whose spacing is not a period) are never warned.
#include <gtest/gtest.h>

#include "cutter_dem/cutting/cut_sampling.hpp"

namespace drillsim::dem::cutting {
namespace {

CutSetup with_force_frequency(double hz, double output_interval) {
  CutSetup s;
  s.output_interval = output_interval;
  s.force = TimeProfile::sines(0.3e6, {SineTerm{0.3, hz, 0.0}});
  return s;
}

TEST(CutSampling, ASineWithFewerThanEightSamplesPerPeriodIsWarnedNamingTheKeyAndTheInterval) {
  const auto w = undersampled_profiles(with_force_frequency(10e3, 4e-5));  // 2.5 samples per period
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("loading.force"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("numerics.output_interval"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("1e-05"), std::string::npos) << w[0];  // period / 10, the interval that draws it
  EXPECT_EQ(w[0].find("aliases"), std::string::npos) << w[0];  // 2.5 is above Nyquist's 2
}

TEST(CutSampling, BelowNyquistTheWarningSaysItAliases) {
  const auto w = undersampled_profiles(with_force_frequency(20e3, 4e-5));  // 1.25 samples per period
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("aliases"), std::string::npos) << w[0];
}

TEST(CutSampling, EightSamplesPerPeriodOrMoreAndConstantsAreNotWarned) {
  EXPECT_TRUE(undersampled_profiles(with_force_frequency(3125.0, 4e-5)).empty());  // exactly 8 samples
  EXPECT_EQ(undersampled_profiles(with_force_frequency(3200.0, 4e-5)).size(), 1u);  // just under 8
  CutSetup c;
  c.output_interval = 1.0;  // a constant load: no period at any interval
  EXPECT_TRUE(undersampled_profiles(c).empty());
  c.speed = TimeProfile::tabulated({0.0, 1e-6, 2e-6}, {1.0, 2.0, 1.0});  // a table's spacing is not a period
  EXPECT_TRUE(undersampled_profiles(c).empty());
}

}  // namespace
}  // namespace drillsim::dem::cutting
