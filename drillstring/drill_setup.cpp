#include "drillstring/drill_setup.hpp"

#include "core/error.hpp"

namespace drillsim::drillstring {

void ContactParameters::validate(const std::string& where) const {
  if (!(stiffness > 0)) throw InputError(where + ": contact stiffness must be > 0");
  if (!(damping >= 0)) throw InputError(where + ": contact damping must be >= 0");
  if (!(damping_depth > 0)) throw InputError(where + ": contact damping depth must be > 0");
  if (!(stick_speed > 0)) throw InputError(where + ": stick regularisation speed must be > 0");
  if (!(bhp >= 0)) throw InputError(where + ": BHP must be >= 0");
}

void TopAxial::validate(const std::string& where) const {
  if (!(wob >= 0)) throw InputError(where + ": WOB must be >= 0");
  if (!(line_stiffness > 0)) throw InputError(where + ": line stiffness must be > 0");
  if (!(line_damping >= 0)) throw InputError(where + ": line damping must be >= 0");
  if (!(gain_p >= 0 && gain_i >= 0)) throw InputError(where + ": auto-driller gains must be >= 0");
}

void TopDrive::validate(const std::string& where) const {
  if (!(speed >= 0)) throw InputError(where + ": top drive speed must be >= 0");
  if (!(stiffness > 0)) throw InputError(where + ": top drive stiffness must be > 0");
  if (!(damping >= 0)) throw InputError(where + ": top drive damping must be >= 0");
  if (mode == Mode::PiMotor && !(inertia > 0)) throw InputError(where + ": motor inertia must be > 0");
  if (!(gain_p >= 0 && gain_i >= 0)) throw InputError(where + ": speed controller gains must be >= 0");
  if (!(ramp_time >= 0)) throw InputError(where + ": ramp time must be >= 0");
}

void VardExcitation::validate(const std::string& where) const {
  if (!active) return;
  if (!(frequency > 0)) throw InputError(where + ": VARD frequency must be > 0");
  if (!(amplitude >= 0)) throw InputError(where + ": VARD amplitude must be >= 0");
  if (!(ramp_time >= 0)) throw InputError(where + ": VARD ramp time must be >= 0");
}

void SolverSettings::validate(const std::string& where) const {
  if (!(rtol > 0 && rtol < 1)) throw InputError(where + ": rtol must be in (0, 1)");
  if (!(atol_scale > 0)) throw InputError(where + ": atol scale must be > 0");
  if (!(element_factor > 0)) throw InputError(where + ": element factor must be > 0");
  if (max_steps < 1) throw InputError(where + ": max steps must be >= 1");
  if (!(max_step >= 0)) throw InputError(where + ": max step must be >= 0");
  if (max_order < 1 || max_order > 5) throw InputError(where + ": max order must be in 1..5");
}

SolverSettings solver_preset(const std::string& name) {
  SolverSettings s;
  s.preset = name;
  if (name == "coarse") {
    s.rtol = 1e-3;
    s.element_factor = 0.5;
  } else if (name == "fine") {
    s.rtol = 1e-6;
    s.element_factor = 2.0;
  } else if (name == "default") {
    s.rtol = 1e-4;
    s.element_factor = 1.0;
  } else {
    throw InputError("unknown solver preset '" + name + "' (coarse, default, fine)");
  }
  return s;
}

void DrillSetup::validate(const std::string& where) const {
  string.validate(where);
  contact.validate(where);
  top_axial.validate(where);
  top_drive.validate(where);
  vard.validate(where);
  solver.validate(where);
  if (vard.active && string.vard_section() < 0)
    throw InputError(where + ": the scene drives a VARD tool but the drillstring has no section of kind 'vard'");
  if (!(duration > 0)) throw InputError(where + ": duration must be > 0");
  if (!(output_interval > 0 && output_interval <= duration)) throw InputError(where + ": output interval must be in (0, duration]");
  if (!(steady_after >= 0 && steady_after < duration)) throw InputError(where + ": steady_after must be in [0, duration)");
  if (!(stick_event_speed > 0)) throw InputError(where + ": stick event speed must be > 0");
  for (double s : cutter_shares)
    if (!(s >= 0)) throw InputError(where + ": cutter shares must be >= 0");
}

}  // namespace drillsim::drillstring
