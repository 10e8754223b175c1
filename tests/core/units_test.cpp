// Units: config strings with units are read as SI, and a unit that does not fit is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/units.hpp"

using drillsim::parse_quantity;
using drillsim::Quantity;

namespace {
double si(const char* text, Quantity q, double bare = 1.0) {
  std::string why;
  const auto v = parse_quantity(text, q, bare, &why);
  EXPECT_TRUE(v.has_value()) << text << ": " << why;
  return v.value_or(std::nan(""));
}
bool refused(const char* text, Quantity q) {
  std::string why;
  return !parse_quantity(text, q, 1.0, &why).has_value() && !why.empty();
}
}  // namespace

TEST(Units, DesignExamplesConvertToSI) {
  EXPECT_DOUBLE_EQ(si("83 GPa", Quantity::Pressure), 83e9);
  EXPECT_DOUBLE_EQ(si("1.4 mm", Quantity::Length), 1.4e-3);
  EXPECT_DOUBLE_EQ(si("91 MPa", Quantity::Pressure), 91e6);
  EXPECT_DOUBLE_EQ(si("2620 kg/m3", Quantity::Density), 2620.0);
  EXPECT_DOUBLE_EQ(si("80 kN", Quantity::Force), 80e3);
  EXPECT_NEAR(si("30 klbf", Quantity::Force), 133446.648, 1e-3);
  EXPECT_NEAR(si("120 rpm", Quantity::AngularSpeed), 120 * 2 * std::numbers::pi / 60, 1e-12);
  EXPECT_DOUBLE_EQ(si("2 MPa", Quantity::Pressure), 2e6);
  EXPECT_NEAR(si("3000 psi", Quantity::Pressure), 20.684271879e6, 1e-2);
  EXPECT_DOUBLE_EQ(si("13 mm", Quantity::Length), 0.013);
  EXPECT_NEAR(si("8.5 in", Quantity::Length), 0.2159, 1e-12);
  EXPECT_NEAR(si("20 deg", Quantity::Angle), 20 * std::numbers::pi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(si("300 Hz", Quantity::Frequency), 300.0);
  EXPECT_NEAR(si("15 m/h", Quantity::Speed), 15.0 / 3600, 1e-15);
  EXPECT_NEAR(si("50 ft/h", Quantity::Speed), 50 * 0.3048 / 3600, 1e-15);
  EXPECT_DOUBLE_EQ(si("1 MN/m", Quantity::ForcePerLength), 1e6);
  EXPECT_DOUBLE_EQ(si("83 GN/m", Quantity::Stiffness), 83e9);
}

TEST(Units, SpellingVariantsAreAccepted) {
  EXPECT_DOUBLE_EQ(si("2620kg/m^3", Quantity::Density), 2620.0);
  EXPECT_DOUBLE_EQ(si("2620 kg/m³", Quantity::Density), 2620.0);
  EXPECT_DOUBLE_EQ(si("  -3 mm ", Quantity::Length), -3e-3);
  EXPECT_DOUBLE_EQ(si("1e-3 m", Quantity::Length), 1e-3);
  EXPECT_DOUBLE_EQ(si("5 kN·m", Quantity::Torque), 5e3);
  EXPECT_DOUBLE_EQ(si("5 kN m", Quantity::Torque), 5e3);
}

TEST(Units, BareNumbersAreSIOrTheFieldsBareUnit) {
  EXPECT_DOUBLE_EQ(si("0.5", Quantity::Dimensionless), 0.5);
  EXPECT_DOUBLE_EQ(si("1500", Quantity::Force), 1500.0);
  EXPECT_NEAR(si("60", Quantity::AngularSpeed, 2 * std::numbers::pi / 60), 2 * std::numbers::pi, 1e-12);
}

TEST(Units, UnitsThatDoNotFitAreRefused) {
  EXPECT_TRUE(refused("3 mm", Quantity::Pressure));
  EXPECT_TRUE(refused("120 rpm", Quantity::Frequency));   // a rotation rate is not a frequency
  EXPECT_TRUE(refused("300 Hz", Quantity::AngularSpeed));
  EXPECT_TRUE(refused("20 deg", Quantity::Dimensionless));
  EXPECT_TRUE(refused("1 MN/m", Quantity::Force));         // per-width force is not a force
  EXPECT_TRUE(refused("3 furlongs", Quantity::Length));    // unknown unit
  EXPECT_TRUE(refused("mm", Quantity::Length));            // no number
  EXPECT_TRUE(refused("", Quantity::Length));
}
