#pragma once
// Integrates the drillstring ODE with CVODE (BDF, Newton, banded direct solver, analytic
// Jacobian), finds the events (lift-off, landing, stick, slip) by root finding, and records the
// observables on a fixed output grid and at every event. A CVODE failure raises SimulationError
// naming the time reached and CVODE's flag.
#include <array>
#include <string>
#include <vector>

#include "drillstring/drill_model.hpp"

namespace drillsim::drillstring {

/// Channels recorded on the output grid, one vector each.
struct DrillSeries {
  std::vector<double> time, wob, tob, bit_speed, rop, bit_position, hole_bottom, penetration;
  std::vector<double> hook_load, surface_torque, surface_speed, vard_force;
  void push(double t, const Observables& o);
  std::size_t size() const { return time.size(); }
};

struct DrillEvent {
  enum class Kind { LiftOff, Landing, Stick, Slip };
  Kind kind;
  double time = 0;       // s
  double wob = 0;        // N at the event
  double bit_speed = 0;  // rad/s
};
const char* event_name(DrillEvent::Kind k);

struct SolverStats {
  long steps = 0, rhs_evals = 0, jacobian_evals = 0, linear_setups = 0, error_test_fails = 0;
  long nonlinear_iters = 0, nonlinear_fails = 0, root_evals = 0;
  int last_order = 0;
  double last_step = 0;
  int states = 0, upper_bandwidth = 0, lower_bandwidth = 0;
};

struct EnergyBalance {
  std::array<double, kEnergyFlows> integrated{};  // J, each flow integrated over the run
  double stored_change = 0;  // J, stored(t_end) − stored(0)
  double residual = 0;       // J, inputs − dissipated − stored change
  double gross = 0;          // J, sum of |each term| (the scale the residual is measured against)
  double residual_fraction() const { return gross > 0 ? std::abs(residual) / gross : 0.0; }
};

struct DrillResult {
  DrillSeries series;
  std::vector<DrillEvent> events;
  SolverStats stats;
  EnergyBalance energy;
  double simulated_time = 0;  // s
  double wall_seconds = 0;    // s, the integration alone
  double cpu_seconds = 0;     // s, processor time of the integration (unaffected by other load)
  long clamped_bit_queries = 0;
};

DrillResult simulate(const DrillModel& model, bool show_progress = false);

}  // namespace drillsim::drillstring
