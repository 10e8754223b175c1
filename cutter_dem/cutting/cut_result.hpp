#pragma once
// What a cut produced: the time series, the summary figures, the cracks and snapshots.
// Sign conventions: the horizontal force is the rock's resistance to the cut (positive against the
// motion), the vertical force the rock's upward reaction on the cutter; work is done BY the cutter
// ON the rock. Forces are per metre of thickness (2D), energies J per metre.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cutter_dem/benchmark/memory_use.hpp"
#include "cutter_dem/cutting/cutter_geometry.hpp"
#include "cutter_dem/engine/broken_bond.hpp"
#include "cutter_dem/engine/particle_snapshot.hpp"

namespace drillsim::dem::cutting {

/// One sample every output interval (t = 0 when the cutter starts to move).
struct CutSeries {
  std::vector<double> time_s, tip_x_m, tip_y_m;
  std::vector<double> depth_m;                 // C(t): tip depth below the original surface
  std::vector<double> running_mean_depth_m;    // C̄(t) = (1/t) ∫₀ᵗ C dt
  std::vector<double> force_horizontal_N_per_m, force_vertical_N_per_m;  // averaged over the interval
  std::vector<double> applied_force_N_per_m, speed_m_per_s, pressure_Pa;
  std::vector<double> pressure_force_on_cutter_y_N_per_m;  // the fluid's push on the wetted face and flank
  std::vector<double> work_horizontal_J_per_m, work_vertical_J_per_m;    // ME split, from t = 0
  std::vector<double> cracks_tensile, cracks_shear, bonds_left, particles_removed, grains_crushed;
  // The rock's energy account since the cutter was placed (J/m).
  std::vector<double> energy_input_J_per_m;    // cutter + walls + pressure work
  std::vector<double> energy_pressure_J_per_m; // pressure work on the rock (part of the input)
  std::vector<double> energy_kinetic_J_per_m, energy_strain_J_per_m;  // change in stored energy
  std::vector<double> energy_friction_J_per_m, energy_damping_J_per_m, energy_bonds_J_per_m,
      energy_removed_J_per_m, energy_crushing_J_per_m;
  std::vector<double> energy_residual_J_per_m; // Δstored − (input − dissipated)
  std::size_t size() const { return time_s.size(); }
  /// Every column, in the order of the struct (for sizing them together).
  std::vector<std::vector<double>*> columns() {
    return {&time_s, &tip_x_m, &tip_y_m, &depth_m, &running_mean_depth_m, &force_horizontal_N_per_m,
            &force_vertical_N_per_m, &applied_force_N_per_m, &speed_m_per_s, &pressure_Pa,
            &pressure_force_on_cutter_y_N_per_m, &work_horizontal_J_per_m, &work_vertical_J_per_m, &cracks_tensile,
            &cracks_shear, &bonds_left, &particles_removed, &grains_crushed, &energy_input_J_per_m,
            &energy_pressure_J_per_m, &energy_kinetic_J_per_m, &energy_strain_J_per_m, &energy_friction_J_per_m,
            &energy_damping_J_per_m, &energy_bonds_J_per_m, &energy_removed_J_per_m, &energy_crushing_J_per_m,
            &energy_residual_J_per_m};
  }
  void reserve(std::size_t samples) {
    for (std::vector<double>* c : columns()) c->reserve(samples);
  }
};

/// The particles (time: s of cutting, negative before the cut) and the cutter's outline.
struct CutSnapshot : ParticleSnapshot {
  std::vector<Point> cutter;  // its outline, counter-clockwise from the tip
};

struct CutFigures {
  double final_cut_depth_m = 0;                 // C̄ at the end
  double mean_cut_depth_m = 0, mean_cut_depth_stderr_m = 0;  // steady window
  double mean_horizontal_force_N_per_m = 0, mean_horizontal_force_stderr_N_per_m = 0;
  double mean_vertical_force_N_per_m = 0, mean_vertical_force_stderr_N_per_m = 0;
  // The thrust: the rock's upward push plus the fluid pressure's push on the cutter (+ up) over the
  // same window — the downward force that holds the cutter there (cutter_load.hpp: F = F_c,y + P_y at
  // rest). Under force control it is the applied force on average; in a scratch it is the force a
  // force-controlled cut would need at that depth (the force axis of a table made from scratches).
  double mean_thrust_N_per_m = 0, mean_thrust_stderr_N_per_m = 0;
  double steady_state_start_s = 0;
  std::size_t steady_batches = 0;
  double mse_Pa = 0;                            // (ME_h + ME_v) / (C̄ · distance cut)
  double material_removal_rate_m2_per_s = 0;    // C̄ · V̄
  double initial_penetration_rate_m_per_s = 0, initial_penetration_duration_s = 0;
  double settled_depth_m = 0;                   // C at t = 0
  std::int64_t cracks_tensile = 0, cracks_shear = 0;  // since the cutter was placed
  std::int64_t bonds_at_start = -1;  // intact bonds when the cut began (-1: not recorded)
  double energy_horizontal_J_per_m = 0, energy_vertical_J_per_m = 0;
  double energy_residual_fraction = 0;          // |residual| / input
  double cut_length_m = 0, duration_s = 0;
  double mean_speed_m_per_s = 0;
  // A scratch (control: depth) only: the depth held, ε = F_h/(w d) and its standard error, ζ = F_v/F_h.
  double depth_of_cut_m = 0, specific_energy_Pa = 0, specific_energy_stderr_Pa = 0, drag_ratio = 0;
};

struct CutResult {
  CutFigures figures;
  CutSeries series;
  std::vector<BrokenBond> cracks;               // broken after the cutter was placed
  std::vector<CutSnapshot> snapshots;
  // The specimen and the numerics.
  std::size_t particles = 0, bonds_initial = 0;
  double cut_start_world_time_s = 0;            // world clock when the cut began (crack times use it)
  double surface_y_m = 0;                       // the mean of the reference surface below
  // The depth's reference surface (reference_surface.hpp): heights every spacing from x0, m.
  double reference_x0_m = 0, reference_spacing_m = 0;
  std::vector<double> reference_y_m;
  double box_x0 = 0, box_x1 = 0, box_y0 = 0;    // walls (with frame moving_rock: at t = 0, then moving)
  double timestep_s = 0, critical_timestep_s = 0;
  long steps = 0;                               // settle + cut
  double loop_seconds = 0, particle_steps_per_second = 0;
  double energy_total_input_J_per_m = 0, energy_total_residual_J_per_m = 0;
  std::string specimen_hash;
  bool specimen_reused = false;
  std::string stop_reason;
  // The stop rule on the steady mean (stop.stderr_tolerance > 0): the figure it watches (the depth under
  // force control, F_h in a scratch), its standard error / mean at the end (NaN when it could not be
  // told), and whether the tolerance was met — false when the maximum (stop.duration, stop.cut_length)
  // ended the run first.
  bool stop_rule_active = false;
  std::string stop_rule_figure;
  double stop_relative_stderr = 0.0;
  bool stop_tolerance_met = false;
  // Memory (issue 17 item 4): the process before the specimen was built (cut_run.hpp), and what the
  // world's arrays hold at the end of the cut (World::memory_bytes, capacity), bytes.
  MemoryMark memory_at_start;
  std::size_t world_arrays_bytes = 0;
};

}  // namespace drillsim::dem::cutting
