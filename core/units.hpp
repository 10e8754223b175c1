#pragma once
// Physical quantities and the parsing of config values with units.
//
// Inside drillsim every number is SI. A config value is either a plain number (read as SI, or in
// the field's stated bare unit, e.g. rpm for a key named `rpm`) or a string "<number> <unit>",
// e.g. "83 GPa", "1.4 mm", "2620 kg/m3", "30 klbf", "120 rpm", "3000 psi", "8.5 in", "20 deg".
// The unit must fit the quantity the field expects: "3 mm" for a pressure is an error.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace drillsim {

/// Dimension as integer exponents of the base quantities (kg, m, s, rad).
/// The radian is kept as a base so that an angle (deg) or a rotation rate (rpm) cannot be given
/// where a plain number or a frequency (Hz) is meant.
struct Dimension {
  int kg = 0, m = 0, s = 0, rad = 0;
  constexpr bool operator==(const Dimension&) const = default;
};

/// The quantities config fields may ask for. Each maps to a Dimension; `name` is used in messages.
enum class Quantity {
  Dimensionless,   // ratios, counts, fractions
  Length,          // m
  Area,            // m^2
  Mass,            // kg
  Time,            // s
  Speed,           // m/s (also m/h, ft/h, mm/s)
  Acceleration,    // m/s^2
  Force,           // N (also kN, lbf, klbf)
  ForcePerLength,  // N/m: forces in the 2D DEM are per metre of thickness; also stiffness per length
  Pressure,        // Pa (also MPa, GPa, psi, bar); moduli and strengths
  Stiffness,       // N/m (a spring)
  Density,         // kg/m^3 (also g/cm3, ppg)
  Angle,           // rad (also deg)
  Frequency,       // 1/s (Hz)
  AngularSpeed,    // rad/s (also rpm)
  Torque,          // N m (also kN m, ft lbf)
  Energy,          // J
  Inertia,         // kg m^2
  Viscosity,       // Pa s
  DampingAxial,    // N s/m
  DampingTorsional // N m s/rad
};

Dimension dimension_of(Quantity q);
std::string_view quantity_name(Quantity q);

/// Result of parsing "<number> <unit>": the SI value and its dimension.
struct ParsedQuantity {
  double value_si = 0.0;
  Dimension dim;
};

/// Parse a value with a unit ("83 GPa", "1.4mm", "-3 deg"). Returns nothing and sets `why`
/// when the text is not a number followed by a known unit.
std::optional<ParsedQuantity> parse_with_unit(std::string_view text, std::string* why);

/// Parse text as the quantity `q`. A bare number is multiplied by `bare_factor` (1 for SI).
/// Throws InputError-free: returns nothing and sets `why` (caller adds file/line/key).
std::optional<double> parse_quantity(std::string_view text, Quantity q, double bare_factor, std::string* why);

/// Units accepted for a quantity, for help texts and error messages ("Pa, kPa, MPa, GPa, psi, bar").
std::string units_for(Quantity q);

}  // namespace drillsim
