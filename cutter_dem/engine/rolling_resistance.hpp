#pragma once
// Rolling resistance of a contact (pure function): broken rock is angular, and its pieces do not
// roll like disks. A moment opposes the relative rotation of the two touching bodies,
//   M_i = −sign(ω_rel) · min(μ_r R_r F_n, I_r |ω_rel| / Δt),   M_j = −M_i,   ω_rel = ω_i − ω_j,
// with R_r = R_i R_j/(R_i + R_j) (a wall: R_r = R_i, ω_j = 0) and I_r = I_i I_j/(I_i + I_j) (a wall: I_i).
// The first bound is the constant directional torque of Zhou, Wright, Yang, Xu & Yu (1999, Physica A
// 269:536-553), model A of Ai, Chen, Rotter & Ooi (2011, Powder Technol. 206:269-282): μ_r is a
// dimensionless coefficient (the lever arm over R_r), calibrated by a pile's angle of repose. The
// second bound is the moment that stops the relative rotation in this step and no more, so the
// law never reverses a rotation (model A's chatter about ω_rel = 0). It depends on the relative
// rotation only, so it leaves a rigid motion alone; it dissipates −M_i ω_rel Δt ≥ 0 per step.
#include <algorithm>
#include <cmath>

namespace drillsim::dem {

struct RollingResponse {
  double moment = 0.0;  // on i (on j: −moment), N·m/m
  double energy = 0.0;  // dissipated this step, J/m
};

inline RollingResponse rolling_resistance(double omega_rel, double normal_force, double mu_r, double r_roll,
                                          double inertia_reduced, double dt) {
  RollingResponse r;
  const double cap = std::min(mu_r * r_roll * normal_force, inertia_reduced * std::fabs(omega_rel) / dt);
  r.moment = omega_rel > 0.0 ? -cap : (omega_rel < 0.0 ? cap : 0.0);
  r.energy = -r.moment * omega_rel * dt;
  return r;
}

}  // namespace drillsim::dem
