#pragma once
// The headline figures of a drillstring run, computed from its recorded series and events over
// the steady part (t >= steady_after):
//   mean ROP            (h(t_end) − h(t_s)) / (t_end − t_s)
//   WOB mean            mean of the WOB samples
//   WOB amplitude       with a VARD tool: the amplitude of WOB's component at the tool frequency
//                       (lock-in over a whole number of periods); without: half the peak-to-peak
//   transmissibility    WOB amplitude at the tool frequency / tool force amplitude
//   bounces             lift-off events; time off bottom from the lift-off/landing event times
//   stick-slip severity (max − min) / mean of the bit speed
#include "drillstring/drill_simulation.hpp"

namespace drillsim::drillstring {

struct DrillFigures {
  double mean_rop = 0;               // m/s
  double wob_mean = 0;               // N
  double wob_amplitude = 0;          // N
  double wob_peak_to_peak = 0;       // N
  double vard_transmissibility = 0;  // -, 0 without a VARD tool
  long bounce_count = 0;
  double time_off_bottom = 0;        // s
  long stick_count = 0;
  double stick_slip_severity = 0;    // -
  double bit_rpm_mean = 0;           // rpm
  double tob_mean = 0;               // N m
  double mse = 0;                    // Pa, mechanical specific energy (WOB/A + 2π N T/(A ROP))
  double realtime_factor = 0;        // simulated / wall seconds
};

/// Amplitude of the component of x(t) at frequency f over samples with t >= t_from (uniform
/// grid assumed), using the longest whole number of periods that fits.
double amplitude_at(const std::vector<double>& time, const std::vector<double>& x, double f, double t_from);

DrillFigures drill_figures(const DrillModel& model, const DrillResult& result);

}  // namespace drillsim::drillstring
