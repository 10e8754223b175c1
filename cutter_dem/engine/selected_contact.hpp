#pragma once
#include <cmath>

// The linear contact law (contact_law.hpp, linear_contact) written for the batched kernels
// (contact_batch.cpp, bond_batch.cpp): every comparison is taken and its result selected, so the
// compiler can vectorise a loop over pairs. The same floating-point operations in the same order
// as linear_contact, hence the same bits (ContactBatch.*, BondBatch.* check it against the scalar law).
//   F_n = max(0, k_n δ − c_n v_n),  F_s = clamp(F_s⁰ + k_s v_t Δt, ±μ k_n δ) + c_s v_t  (δ = overlap > 0)
// For δ ≤ 0 the contact is gone: forces and spring 0, and (tracked) the spring's energy F_s⁰²/(2k_s)
// is the slip.

namespace drillsim::dem {

struct SelectedContact {
  double normal = 0.0;  // F_n, N/m
  double spring = 0.0;  // the new capped shear spring, N/m
  double shear = 0.0;   // spring + dashpot, N/m
  double slip = 0.0;    // tracked only: slip energy this step, J/m
  double dash = 0.0;    // tracked only: dashpot energy this step, J/m
};

template <bool kTrack>
__attribute__((always_inline)) inline SelectedContact selected_linear_contact(double overlap, double vn, double vt,
                                                                             double sh0, double kn, double cn,
                                                                             double ks, double cs, double mu,
                                                                             double dt) {
  SelectedContact c;
  const bool touch = overlap > 0.0;
  const double fn_elastic = kn * overlap, fn = fn_elastic - cn * vn;
  const bool pushes = 0.0 < fn;
  c.normal = (touch & pushes) ? fn : 0.0;  // std::max(0.0, fn)
  const double trial = sh0 + ks * vt * dt, cap = mu * fn_elastic, neg_cap = -cap;
  const bool below = trial < neg_cap, above = cap < trial;  // std::clamp(trial, -cap, cap)
  const double capped_above = above ? cap : trial;
  c.spring = touch ? (below ? neg_cap : capped_above) : 0.0;
  const double dashpot_shear = cs * vt;
  c.shear = touch ? c.spring + dashpot_shear : 0.0;
  if constexpr (kTrack) {
    const bool has_ks = ks > 0.0;
    const double slip_touch = (std::fabs(trial) - std::fabs(c.spring)) * std::fabs(c.spring) / ks;
    const double slip_ended = 0.5 * sh0 * sh0 / ks;  // the spring's energy when the contact ends
    c.slip = has_ks ? (touch ? slip_touch : slip_ended) : 0.0;
    c.dash = touch ? (-(c.normal - fn_elastic) * vn + dashpot_shear * vt) * dt : 0.0;
  }
  return c;
}

}  // namespace drillsim::dem
