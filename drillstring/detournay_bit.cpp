#include "drillstring/detournay_bit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim::drillstring {
void DetournayBitParameters::validate(const std::string& where) const {
  auto bad = [&](const char* what) { throw InputError(where + ": " + what); };
  if (!(radius > 0)) bad("bit radius must be > 0");
  if (!(specific_energy > 0)) bad("specific energy must be > 0");
  if (!(specific_energy_per_bhp >= 0)) bad("specific energy per BHP must be >= 0");
  if (!(cutting_force_ratio > 0)) bad("cutting force ratio must be > 0");
  if (!(wear_flat_friction >= 0)) bad("wear flat friction must be >= 0");
  if (!(bit_shape_factor > 0)) bad("bit shape factor must be > 0");
  if (!(threshold_wob >= 0)) bad("threshold WOB must be >= 0");
  if (!(threshold_smoothing > 0)) bad("threshold smoothing must be > 0");
  if (!(weakening_excess >= 0)) bad("velocity weakening excess must be >= 0");
  if (!(weakening_speed > 0)) bad("velocity weakening speed must be > 0");
}

double DetournayBit::depth_per_rev(double wob, double bhp) const {
  const double eps = p_.specific_energy + p_.specific_energy_per_bhp * bhp;
  const double s = p_.threshold_smoothing;
  const double x = wob - p_.threshold_wob;
  // smooth (x)₊ that is exactly 0 at WOB = 0 (shifted so that the value at wob = 0 is removed)
  auto sp = [s](double y) { return 0.5 * (y + std::sqrt(y * y + s * s)); };
  const double excess = std::max(0.0, sp(x) - sp(-p_.threshold_wob));
  return excess / (p_.cutting_force_ratio * eps * p_.radius);
}

double DetournayBit::rop(double wob, double omega, double bhp) const {
  return depth_per_rev(wob, bhp) * std::max(0.0, omega) / (2.0 * std::numbers::pi);
}

double DetournayBit::tob(double wob, double /*omega*/, double bhp) const {
  const double eps = p_.specific_energy + p_.specific_energy_per_bhp * bhp;
  const double d = depth_per_rev(wob, bhp);
  // force on the wear flats: the part of WOB not spent cutting (= min(W, W_th), smoothed)
  const double wf = std::max(0.0, wob - p_.cutting_force_ratio * eps * p_.radius * d);
  return 0.5 * eps * p_.radius * p_.radius * d + 0.5 * p_.wear_flat_friction * p_.bit_shape_factor * p_.radius * wf;
}

std::string DetournayBit::describe() const {
  return fmt::format("Detournay bit (a = {:.4g} m, eps = {:.3g} MPa, zeta = {:.3g}, mu = {:.3g}, W_th = {:.3g} kN)",
                     p_.radius, p_.specific_energy / 1e6, p_.cutting_force_ratio, p_.wear_flat_friction,
                     p_.threshold_wob / 1e3);
}

double VelocityWeakeningBit::tob(double wob, double omega, double bhp) const {
  return DetournayBit::tob(wob, omega, bhp) *
         (1.0 + p_.weakening_excess * std::exp(-std::abs(omega) / p_.weakening_speed));
}

std::string VelocityWeakeningBit::describe() const {
  return DetournayBit::describe() + fmt::format(", velocity weakening kappa = {:.3g}, Omega_w = {:.3g} rad/s",
                                                p_.weakening_excess, p_.weakening_speed);
}

// Both switch on smoothly over the first kilonewton of WOB, so lift-off stays a smooth event.
double ConstantTorqueBit::rop(double wob, double omega, double /*bhp*/) const {
  return (1.0 - std::exp(-std::max(0.0, wob) / 1e3)) * rop_per_rev_ * std::max(0.0, omega) / (2.0 * std::numbers::pi);
}
double ConstantTorqueBit::tob(double wob, double, double) const {
  return (1.0 - std::exp(-std::max(0.0, wob) / 1e3)) * torque_;
}
std::string ConstantTorqueBit::describe() const {
  return fmt::format("constant-torque bit ({:.4g} N m, {:.3g} mm/rev)", torque_, rop_per_rev_ * 1e3);
}

}  // namespace drillsim::drillstring
