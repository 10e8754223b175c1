#pragma once
// The dashpot that gives a coefficient of restitution (pure functions).
//
// The contact law (contact_law.hpp) is a linear spring k with a parallel dashpot c = 2β sqrt(m_eff k)
// and a no-tension clamp F_n = max(0, kδ − c v_n). Over a collision it is a damped oscillator
// (ω = sqrt(k/m_eff), ω_d = ω sqrt(1 − β²)), x(t) = (v₀/ω_d) e^{−βωt} sin ω_d t, until the force
// kδ + c δ' first reaches zero, at the phase φ = ω_d t* where (1 − 2β²) sin φ + 2β sqrt(1 − β²) cos φ = 0:
//   φ = π − atan2(2β sqrt(1 − β²), 1 − 2β²),
//   e = |δ'(t*)| / v₀ = exp(−β φ / sqrt(1 − β²)) · |cos φ − β sin φ / sqrt(1 − β²)|
// (Schwager & Pöschel 2007, Phys. Rev. E 75:051304, the clamped ("force-free separation") case).
// The unclamped textbook law e = exp(−πβ/sqrt(1 − β²)) would understate e: a contact set by it
// for e = 0.3 parts at 0.39 (measured, tests/dem/restitution_test.cpp). Clamped, even a critically
// damped contact parts at e ≈ 0.136 (β → 1): deader collisions are out of this law's range.
// The dashpot acts on the relative velocity of the two surfaces only: it leaves rigid and steady
// motion of a body alone (Galilean invariant), unlike local damping.
#include <cmath>

namespace drillsim::dem {

/// e of a head-on collision under the clamped law with dashpot fraction β ∈ [0, 1).
inline double restitution_for_damping_ratio(double beta) {
  if (beta <= 0.0) return 1.0;
  const double wd = std::sqrt(1.0 - beta * beta);
  const double phi = M_PI - std::atan2(2.0 * beta * wd, 1.0 - 2.0 * beta * beta);
  return std::exp(-beta * phi / wd) * std::fabs(std::cos(phi) - beta * std::sin(phi) / wd);
}

/// The smallest restitution the clamped law can give (β → 0.999), and the β of a restitution
/// e ∈ [smallest, 1] (bisection: e(β) falls monotonically on [0, 1)).
inline constexpr double kMaxDampingRatio = 0.999;
inline double smallest_restitution() { return restitution_for_damping_ratio(kMaxDampingRatio); }
inline double damping_ratio_for_restitution(double e) {
  if (e >= 1.0) return 0.0;
  double lo = 0.0, hi = kMaxDampingRatio;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (restitution_for_damping_ratio(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace drillsim::dem
