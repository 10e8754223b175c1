#pragma once
// Local non-viscous damping (pure function): Cundall's local damping as in PFC (Potyondy &
// Cundall 2004, section 2.3; Itasca PFC manual): on each degree of freedom a force
//   F_d = −α |F| sign(v)
// opposing the motion with a magnitude proportional to the unbalanced force, so that it damps
// quasi-static loading without a viscosity that would depend on frequency. sign(0) = 0.
#include <cmath>

namespace drillsim::dem {

inline double local_damping_force(double force, double velocity, double alpha) {
  const double s = static_cast<double>((velocity > 0.0) - (velocity < 0.0));
  return -alpha * std::fabs(force) * s;
}

}  // namespace drillsim::dem
