#include "core/units.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

namespace drillsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInch = 0.0254;              // m
constexpr double kFoot = 0.3048;              // m
constexpr double kPoundForce = 4.4482216152605;  // N
constexpr double kPsi = 6894.757293168;       // Pa
constexpr double kPound = 0.45359237;         // kg
constexpr double kUsGallon = 3.785411784e-3;  // m^3

struct UnitDef {
  double factor;  // SI value of 1 unit
  Dimension dim;
};

constexpr Dimension kNone{};
constexpr Dimension kLen{0, 1, 0, 0};
constexpr Dimension kArea{0, 2, 0, 0};
constexpr Dimension kMass{1, 0, 0, 0};
constexpr Dimension kTime{0, 0, 1, 0};
constexpr Dimension kSpeed{0, 1, -1, 0};
constexpr Dimension kAccel{0, 1, -2, 0};
constexpr Dimension kForce{1, 1, -2, 0};
constexpr Dimension kForcePerLen{1, 0, -2, 0};  // N/m = kg/s^2 (also a spring stiffness)
constexpr Dimension kPressure{1, -1, -2, 0};
constexpr Dimension kDensity{1, -3, 0, 0};
constexpr Dimension kAngle{0, 0, 0, 1};
constexpr Dimension kFreq{0, 0, -1, 0};
constexpr Dimension kAngSpeed{0, 0, -1, 1};
constexpr Dimension kTorque{1, 2, -2, 0};  // N m; treated as distinct from J only by the field
constexpr Dimension kInertia{1, 2, 0, 0};
constexpr Dimension kViscosity{1, -1, -1, 0};
constexpr Dimension kDampAxial{1, 0, -1, 0};
constexpr Dimension kDampTors{1, 2, -1, -1};

// Normalise a unit string: drop spaces and product signs, fold powers ("m^3", "m³" -> "m3").
std::string normalise_unit(std::string_view u) {
  std::string out;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(u[i]);
    if (c == ' ' || c == '*' || c == '.' || c == '^' || c == '\t') continue;
    // UTF-8 middle dot (C2 B7), superscript two (C2 B2), superscript three (C2 B3), degree sign (C2 B0)
    if (c == 0xC2 && i + 1 < u.size()) {
      const unsigned char d = static_cast<unsigned char>(u[i + 1]);
      ++i;
      if (d == 0xB7) continue;
      if (d == 0xB2) { out += '2'; continue; }
      if (d == 0xB3) { out += '3'; continue; }
      if (d == 0xB0) { out += "deg"; continue; }
      out += static_cast<char>(c);
      out += static_cast<char>(d);
      continue;
    }
    out += static_cast<char>(c);
  }
  return out;
}

const std::unordered_map<std::string, UnitDef>& unit_table() {
  static const std::unordered_map<std::string, UnitDef> table = [] {
    std::unordered_map<std::string, UnitDef> t;
    auto add = [&t](std::string_view name, double f, Dimension d) { t[normalise_unit(name)] = {f, d}; };
    // length
    add("m", 1.0, kLen); add("km", 1e3, kLen); add("cm", 1e-2, kLen); add("mm", 1e-3, kLen);
    add("um", 1e-6, kLen); add("µm", 1e-6, kLen); add("in", kInch, kLen); add("ft", kFoot, kLen);
    // area
    add("m2", 1.0, kArea); add("cm2", 1e-4, kArea); add("mm2", 1e-6, kArea); add("in2", kInch * kInch, kArea);
    // mass
    add("kg", 1.0, kMass); add("g", 1e-3, kMass); add("t", 1e3, kMass); add("lb", kPound, kMass);
    // time
    add("s", 1.0, kTime); add("ms", 1e-3, kTime); add("us", 1e-6, kTime); add("µs", 1e-6, kTime);
    add("min", 60.0, kTime); add("h", 3600.0, kTime);
    // speed
    add("m/s", 1.0, kSpeed); add("mm/s", 1e-3, kSpeed); add("cm/s", 1e-2, kSpeed);
    add("m/h", 1.0 / 3600.0, kSpeed); add("ft/h", kFoot / 3600.0, kSpeed); add("ft/s", kFoot, kSpeed);
    add("m/min", 1.0 / 60.0, kSpeed); add("mm/min", 1e-3 / 60.0, kSpeed);
    // acceleration
    add("m/s2", 1.0, kAccel); add("g0", 9.80665, kAccel);
    // force
    add("N", 1.0, kForce); add("kN", 1e3, kForce); add("MN", 1e6, kForce); add("lbf", kPoundForce, kForce);
    add("klbf", 1e3 * kPoundForce, kForce); add("tf", 9806.65, kForce);
    // force per unit length / spring stiffness
    add("N/m", 1.0, kForcePerLen); add("kN/m", 1e3, kForcePerLen); add("MN/m", 1e6, kForcePerLen);
    add("GN/m", 1e9, kForcePerLen); add("N/mm", 1e3, kForcePerLen); add("kN/mm", 1e6, kForcePerLen);
    add("lbf/in", kPoundForce / kInch, kForcePerLen);
    // pressure, modulus, strength
    add("Pa", 1.0, kPressure); add("kPa", 1e3, kPressure); add("MPa", 1e6, kPressure);
    add("GPa", 1e9, kPressure); add("bar", 1e5, kPressure); add("psi", kPsi, kPressure);
    add("ksi", 1e3 * kPsi, kPressure); add("N/m2", 1.0, kPressure);
    // density
    add("kg/m3", 1.0, kDensity); add("g/cm3", 1e3, kDensity); add("ppg", kPound / kUsGallon, kDensity);
    add("lb/gal", kPound / kUsGallon, kDensity);
    // angle
    add("rad", 1.0, kAngle); add("deg", kPi / 180.0, kAngle); add("°", kPi / 180.0, kAngle);
    // frequency and rotation rate
    add("Hz", 1.0, kFreq); add("kHz", 1e3, kFreq); add("1/s", 1.0, kFreq);
    add("rad/s", 1.0, kAngSpeed); add("rpm", 2.0 * kPi / 60.0, kAngSpeed);
    add("rev/s", 2.0 * kPi, kAngSpeed);
    // torque, energy, inertia
    add("Nm", 1.0, kTorque); add("kNm", 1e3, kTorque); add("ftlbf", kFoot * kPoundForce, kTorque);
    add("kftlbf", 1e3 * kFoot * kPoundForce, kTorque); add("J", 1.0, kTorque); add("kJ", 1e3, kTorque);
    add("J/m", 1.0, kForce); add("kgm2", 1.0, kInertia);
    // viscosity and damping
    add("Pas", 1.0, kViscosity); add("cP", 1e-3, kViscosity); add("mPas", 1e-3, kViscosity);
    add("Ns/m", 1.0, kDampAxial); add("Nms/rad", 1.0, kDampTors); add("Nms", 1.0, kDampTors);
    return t;
  }();
  return table;
}

}  // namespace

Dimension dimension_of(Quantity q) {
  switch (q) {
    case Quantity::Dimensionless: return kNone;
    case Quantity::Length: return kLen;
    case Quantity::Area: return kArea;
    case Quantity::Mass: return kMass;
    case Quantity::Time: return kTime;
    case Quantity::Speed: return kSpeed;
    case Quantity::Acceleration: return kAccel;
    case Quantity::Force: return kForce;
    case Quantity::ForcePerLength: return kForcePerLen;
    case Quantity::Pressure: return kPressure;
    case Quantity::Stiffness: return kForcePerLen;
    case Quantity::Density: return kDensity;
    case Quantity::Angle: return kAngle;
    case Quantity::Frequency: return kFreq;
    case Quantity::AngularSpeed: return kAngSpeed;
    case Quantity::Torque: return kTorque;
    case Quantity::Energy: return kTorque;
    case Quantity::Inertia: return kInertia;
    case Quantity::Viscosity: return kViscosity;
    case Quantity::DampingAxial: return kDampAxial;
    case Quantity::DampingTorsional: return kDampTors;
  }
  return kNone;
}

std::string_view quantity_name(Quantity q) {
  switch (q) {
    case Quantity::Dimensionless: return "a plain number";
    case Quantity::Length: return "a length";
    case Quantity::Area: return "an area";
    case Quantity::Mass: return "a mass";
    case Quantity::Time: return "a time";
    case Quantity::Speed: return "a speed";
    case Quantity::Acceleration: return "an acceleration";
    case Quantity::Force: return "a force";
    case Quantity::ForcePerLength: return "a force per unit length";
    case Quantity::Pressure: return "a pressure or modulus";
    case Quantity::Stiffness: return "a stiffness";
    case Quantity::Density: return "a density";
    case Quantity::Angle: return "an angle";
    case Quantity::Frequency: return "a frequency";
    case Quantity::AngularSpeed: return "a rotation rate";
    case Quantity::Torque: return "a torque";
    case Quantity::Energy: return "an energy";
    case Quantity::Inertia: return "a moment of inertia";
    case Quantity::Viscosity: return "a viscosity";
    case Quantity::DampingAxial: return "an axial damping coefficient";
    case Quantity::DampingTorsional: return "a torsional damping coefficient";
  }
  return "a value";
}

std::optional<ParsedQuantity> parse_with_unit(std::string_view text, std::string* why) {
  std::size_t b = 0, e = text.size();
  while (b < e && (text[b] == ' ' || text[b] == '\t')) ++b;
  while (e > b && (text[e - 1] == ' ' || text[e - 1] == '\t')) --e;
  std::string_view s = text.substr(b, e - b);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0.0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), value);
  if (res.ec != std::errc()) {
    if (why) *why = fmt::format("'{}' is not a number with a unit", text);
    return std::nullopt;
  }
  const std::string_view rest = s.substr(static_cast<std::size_t>(res.ptr - s.data()));
  const std::string unit = normalise_unit(rest);
  if (unit.empty()) return ParsedQuantity{value, kNone};
  const auto& table = unit_table();
  const auto it = table.find(unit);
  if (it == table.end()) {
    if (why) *why = fmt::format("unknown unit '{}'", rest.substr(rest.find_first_not_of(" \t")));
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    if (why) *why = fmt::format("'{}' is not finite", text);
    return std::nullopt;
  }
  return ParsedQuantity{value * it->second.factor, it->second.dim};
}

std::optional<double> parse_quantity(std::string_view text, Quantity q, double bare_factor, std::string* why) {
  std::string local_why;
  const auto parsed = parse_with_unit(text, &local_why);
  if (!parsed) {
    if (why) *why = local_why + " (expected " + std::string(quantity_name(q)) + ", e.g. in " + units_for(q) + ")";
    return std::nullopt;
  }
  const Dimension want = dimension_of(q);
  if (parsed->dim == kNone) return parsed->value_si * bare_factor;  // bare number
  if (!(parsed->dim == want)) {
    if (why) {
      *why = fmt::format("'{}' is not {} (use {})", text, quantity_name(q), units_for(q));
    }
    return std::nullopt;
  }
  return parsed->value_si;
}

std::string units_for(Quantity q) {
  const Dimension want = dimension_of(q);
  if (want == kNone) return "a plain number";
  // Stable, readable order: the table's insertion order is lost in the hash map, so list by hand.
  static const std::vector<std::string> order = {
      "m", "mm", "cm", "km", "in", "ft", "m2", "mm2", "kg", "g", "lb", "s", "ms", "min", "h", "m/s", "mm/s",
      "m/h", "ft/h", "m/s2", "N", "kN", "MN", "lbf", "klbf", "N/m", "kN/m", "MN/m", "GN/m", "Pa", "kPa", "MPa",
      "GPa", "bar", "psi", "kg/m3", "g/cm3", "ppg", "rad", "deg", "Hz", "kHz", "rad/s", "rpm", "Nm", "kNm",
      "ftlbf", "J", "kgm2", "Pas", "cP", "Ns/m", "Nms/rad"};
  std::string out;
  for (const auto& u : order) {
    const auto it = unit_table().find(u);
    if (it != unit_table().end() && it->second.dim == want) {
      if (!out.empty()) out += ", ";
      out += u;
    }
  }
  return out;
}

}  // namespace drillsim
