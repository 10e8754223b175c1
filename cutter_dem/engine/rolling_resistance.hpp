#pragma once
// Rolling resistance of a contact (pure functions): broken rock is angular, and its pieces do not
// roll like disks. The elastic–plastic spring ("model C") of Ai, Chen, Rotter & Ooi (2011, Powder
// Technol. 206:269-282, eqs. 12-16; after Iwashita & Oda 1998): a rolling moment on i that resists
// the relative rotation ω_rel = ω_i − ω_j (on j: −M),
//   M ← M − k_r ω_rel Δt,   |M| ≤ μ_r R_r F_n   (slip when capped),   k_r = 2.25 k_n μ_r² R_r²,
// with R_r = R_i R_j/(R_i + R_j) (a wall: R_r = R_i, ω_j = 0). μ_r is dimensionless (the lever arm
// over R_r), calibrated by a pile's angle of repose. Like the shear spring, M is contact state:
// kept for the life of the contact and carried over rebuilds by pair key. It depends on the
// relative rotation only, so it leaves a rigid motion alone; its slip dissipates
// (|M_trial| − |M|) |M| / k_r, booked with friction, and the spring holds M²/(2 k_r).
// (Model A, a constant moment −sign(ω_rel) μ_r R_r F_n without state, was tried first: it chatters
// about ω_rel = 0, and its dissipation cannot be booked consistently — a cut's energy account
// was off by half its input.)
#include <algorithm>
#include <cmath>

namespace drillsim::dem {

struct RollingResponse {
  double moment = 0.0;  // the new rolling moment on i (on j: −moment), the contact's state, N·m/m
  double slip = 0.0;    // energy dissipated by rolling slip this step, J/m
};

/// k_r of a contact of normal stiffness kn (N/m), rolling friction μ_r and rolling radius R_r (m).
inline double rolling_stiffness(double kn, double mu_r, double r_roll) {
  return 2.25 * kn * mu_r * mu_r * r_roll * r_roll;
}

/// One step of the rolling spring: previous moment m_prev, relative rotation rate omega_rel (rad/s),
/// elastic normal force fn (N/m).
inline RollingResponse rolling_resistance(double omega_rel, double fn, double m_prev, double mu_r, double r_roll,
                                          double kr, double dt) {
  RollingResponse r;
  const double trial = m_prev - kr * omega_rel * dt;
  const double cap = mu_r * r_roll * std::max(0.0, fn);
  r.moment = std::clamp(trial, -cap, cap);
  r.slip = kr > 0.0 ? (std::fabs(trial) - std::fabs(r.moment)) * std::fabs(r.moment) / kr : 0.0;
  return r;
}

/// Energy the rolling spring holds, J/m (released as friction when the contact ends).
inline double rolling_strain_energy(double moment, double kr) { return kr > 0.0 ? 0.5 * moment * moment / kr : 0.0; }

}  // namespace drillsim::dem
