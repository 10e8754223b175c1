#pragma once
// The bit–rock contact as pure functions (no state): the bit node at axial position u (m, down)
// and speed v presses on the hole bottom h through a stiff spring with a damper that fades in with
// the penetration (Hunt & Crossley 1975, J. Appl. Mech. 42:440), so the force is continuous at
// first touch and never pulls:
//     δ   = u − h
//     WOB = max(0, k_c δ₊ + c_c min(1, δ₊/δ_d) (v − ḣ)),    ḣ = ROP(k_c δ₊, Ω, BHP)
// The hole bottom advances with the rate the elastic part of the contact force sets (ROP is taken
// at k_c δ₊, not at the damped WOB, which keeps ḣ explicit).
// The torque of a bit that may stop is regularised (smooth stick):
//     TOB_eff = TOB(WOB, |Ω|, BHP) tanh(Ω / Ω_reg),
// which reaches the sliding torque within a few Ω_reg and lets a stuck bit creep instead of
// switching the equations (Karnopp-like stick without a discontinuity; Ω_reg ≪ the speeds of interest).
#include <algorithm>
#include <cmath>

#include "drillstring/bit_response.hpp"

namespace drillsim::drillstring {

struct ContactParameters {
  double stiffness = 1e9;           // N/m, k_c (rock + bit cutters in series)
  double damping = 2e5;             // N s/m, c_c at full engagement
  double damping_depth = 1e-5;      // m, δ_d: penetration over which the damper fades in
  double stick_speed = 0.05;        // rad/s, Ω_reg
  double bhp = 0.0;                 // Pa, bottomhole pressure the bit drills under
  void validate(const std::string& where) const;
};

struct BitForces {
  double wob = 0.0;        // N, on the bit, upwards on the string
  double tob = 0.0;        // N m, against the rotation
  double rop = 0.0;        // m/s, ḣ
  double penetration = 0.0;// m, δ (negative: off bottom)
};

inline BitForces bit_forces(const BitResponse& bit, const ContactParameters& p, double u, double v, double h,
                            double omega) {
  BitForces f;
  f.penetration = u - h;
  const double d = std::max(0.0, f.penetration);
  const double elastic = p.stiffness * d;
  const double speed = std::abs(omega);
  f.rop = omega > 0.0 ? bit.rop(elastic, omega, p.bhp) : 0.0;
  const double engage = std::min(1.0, d / p.damping_depth);
  f.wob = std::max(0.0, elastic + p.damping * engage * (v - f.rop));
  f.tob = f.wob > 0.0 ? bit.tob(f.wob, speed, p.bhp) * std::tanh(omega / p.stick_speed) : 0.0;
  return f;
}

}  // namespace drillsim::drillstring
