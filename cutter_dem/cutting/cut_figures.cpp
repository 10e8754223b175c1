#include "cutter_dem/cutting/cut_figures.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/steady_state.hpp"

namespace drillsim::dem::cutting {

CutFigures compute_cut_figures(const CutSeries& s, double distance, double depth_of_cut) {
  CutFigures f;
  const std::size_t n = s.size();
  if (n == 0) return f;
  f.duration_s = s.time_s.back();
  f.cut_length_m = distance;
  f.final_cut_depth_m = s.running_mean_depth_m.back();
  f.settled_depth_m = s.depth_m.front();
  // Steady window from the depth; the forces use the same window (samples after t = 0 only: the
  // first sample holds the settled state, not an interval average).
  const std::vector<double> depth(s.depth_m.begin() + 1, s.depth_m.end());
  const std::vector<double> fh(s.force_horizontal_N_per_m.begin() + 1, s.force_horizontal_N_per_m.end());
  const std::vector<double> fv(s.force_vertical_N_per_m.begin() + 1, s.force_vertical_N_per_m.end());
  if (!depth.empty()) {
    // A scratch holds the depth: its transient is the force's (the cutter entering the rock).
    const SteadyStateEstimate d = depth_of_cut > 0 ? batch_means(depth, steady_state(fh).start_index) : steady_state(depth);
    f.mean_cut_depth_m = d.mean;
    f.mean_cut_depth_stderr_m = d.stderr_;
    f.steady_batches = d.batches;
    f.steady_state_start_s = s.time_s[d.start_index + 1];
    const SteadyStateEstimate h = batch_means(fh, d.start_index);
    f.mean_horizontal_force_N_per_m = h.mean;
    f.mean_horizontal_force_stderr_N_per_m = h.stderr_;
    f.mean_vertical_force_N_per_m = mean_of(fv, d.start_index, fv.size());
    f.mean_vertical_force_stderr_N_per_m = batch_means(fv, d.start_index).stderr_;
    std::vector<double> thrust = fv;
    if (s.pressure_force_on_cutter_y_N_per_m.size() == s.force_vertical_N_per_m.size())
      for (std::size_t i = 0; i < thrust.size(); ++i) thrust[i] += s.pressure_force_on_cutter_y_N_per_m[i + 1];
    const SteadyStateEstimate th = batch_means(thrust, d.start_index);
    f.mean_thrust_N_per_m = th.mean;
    f.mean_thrust_stderr_N_per_m = th.stderr_;
  }
  if (depth_of_cut > 0) {  // intrinsic specific energy and drag ratio (Detournay & Defourny 1992), w = 1 m
    f.depth_of_cut_m = depth_of_cut;
    f.specific_energy_Pa = f.mean_horizontal_force_N_per_m / depth_of_cut;
    f.specific_energy_stderr_Pa = f.mean_horizontal_force_stderr_N_per_m / depth_of_cut;
    f.drag_ratio = f.mean_horizontal_force_N_per_m != 0
                       ? f.mean_vertical_force_N_per_m / f.mean_horizontal_force_N_per_m
                       : std::numeric_limits<double>::quiet_NaN();
  }
  f.mean_speed_m_per_s = f.duration_s > 0 ? distance / f.duration_s : 0.0;
  f.material_removal_rate_m2_per_s = f.final_cut_depth_m * f.mean_speed_m_per_s;
  f.energy_horizontal_J_per_m = s.work_horizontal_J_per_m.back();
  f.energy_vertical_J_per_m = s.work_vertical_J_per_m.back();
  const double volume = f.final_cut_depth_m * distance;
  f.mse_Pa = (f.energy_horizontal_J_per_m + f.energy_vertical_J_per_m) / volume;
  // Initial penetration.
  const double target = 0.9 * f.mean_cut_depth_m;
  if (f.mean_cut_depth_m > f.settled_depth_m) {
    for (std::size_t i = 1; i < n; ++i)
      if (s.depth_m[i] >= target) {
        f.initial_penetration_duration_s = s.time_s[i];
        f.initial_penetration_rate_m_per_s = (s.depth_m[i] - f.settled_depth_m) / s.time_s[i];
        break;
      }
  }
  f.cracks_tensile = static_cast<std::int64_t>(s.cracks_tensile.back());
  f.cracks_shear = static_cast<std::int64_t>(s.cracks_shear.back());
  if (!s.bonds_left.empty()) f.bonds_at_start = static_cast<std::int64_t>(s.bonds_left.front());
  const double input = s.energy_input_J_per_m.back();
  f.energy_residual_fraction = input != 0 ? std::fabs(s.energy_residual_J_per_m.back()) / std::fabs(input) : 0.0;
  // A cut that removed no rock has no energy per volume: +inf (null in summary.json), never 0 or a
  // negative number, as the bit and drill scenes write it.
  if (depth_of_cut <= 0 && !cut_did_not_cut(f).empty()) f.mse_Pa = std::numeric_limits<double>::infinity();
  return f;
}

std::string cut_did_not_cut(const CutFigures& f) {
  if (!(f.mean_cut_depth_m > 0) || !(f.final_cut_depth_m > 0))
    return fmt::format("the cutter did not cut: mean depth {:.3g} m, final depth {:.3g} m (the cutter stayed on or "
                       "above the rock's surface); mse_Pa is undefined (null)",
                       f.mean_cut_depth_m, f.final_cut_depth_m);
  if (f.bonds_at_start == 0)  // nothing left to break: every bond failed before the cut (a specimen too weak to stand)
    return fmt::format("the cutter did not cut rock: the specimen had no intact bond when the cut began (every bond broke "
                       "as it was released and loaded), so the mean depth {:.3g} m is a cutter's way through a "
                       "cohesionless bed of grains, not a cut; check the material's bond strengths; mse_Pa is undefined "
                       "(null)",
                       f.mean_cut_depth_m);
  if (f.cracks_tensile + f.cracks_shear == 0)
    return fmt::format("the cutter did not cut: no bond broke (mean depth {:.3g} m is elastic indentation, no rock "
                       "was cut loose); mse_Pa is undefined (null)",
                       f.mean_cut_depth_m);
  return {};
}

}  // namespace drillsim::dem::cutting
