#pragma once
// The dynamic check of the VARD effect on chosen cutters (design README, "The chain"): the
// drillstring's per-cutter force F_i(t) = s_i WOB(t) and the cutter's speed V_i(t) = r_i Ω_bit(t),
// over the last `window` seconds of the drill run, drive a DEM cut of that cutter; its mean cut depth
// is compared with the quasi-static estimates from the table:
//   static  C̄(f̄_i, V̄_i, P)            the table at the mean force and speed
//   quasi   ⟨C̄(f_i(t), V_i(t), P)⟩     the table followed along the profile (no dynamics)
//   dem     the DEM's steady mean cut depth under the profile (dynamic)
//
// With a scratch as the base cut (`cut.loading.control: depth`, as a scratch table's cuts are) the
// DEM is held to the depth the table gives along the profile, d_i(t) = C̄(f_i(t), V_i(t), P), and
// what is compared is force: the DEM's mean thrust against the mean force the string pushed the
// cutter with (f̄_i), and its mean F_h against the table's along the profile — the table (quasi-
// static) against the DEM (dynamic) for per-cutter forces (../shared/design/fidelity.md, "coupling").
//
//   dem_check:
//     cutters: [5, 20]                # cutter numbers, from 1
//     cut: ../scenes/cut_carthage.yaml   # the base cut (material, cutter, fidelity); its loading is replaced
//     window: 0.1 s                   # the last part of the drill run sent to the DEM
#include <filesystem>
#include <vector>

#include "core/config.hpp"
#include "core/summary.hpp"
#include "core/surrogate_table.hpp"
#include "cutter_dem/cutting/cut_setup.hpp"
#include "drillstring/drill_simulation.hpp"

namespace drillsim::app {

struct DemCheckSpec {
  std::vector<long> cutters;         // numbers from 1
  dem::cutting::CutSetup base;
  double window = 0.1;               // s
};

struct DemCheckCutter {
  long number = 0;
  std::vector<double> time_s, force_N_per_m, speed_m_per_s;  // the profile sent to the DEM
  std::vector<double> applied_force_N_per_m;                 // what the DEM applied, at its output times
  std::vector<double> dem_time_s;
  double mean_force_N_per_m = 0, mean_speed_m_per_s = 0;
  double depth_static_m = 0, depth_quasi_static_m = 0;       // from the table
  double depth_dem_m = 0, depth_dem_stderr_m = 0;            // DEM steady mean
  double horizontal_force_dem_N_per_m = 0, horizontal_force_quasi_static_N_per_m = 0;
  double horizontal_force_dem_stderr_N_per_m = 0;
  bool scratch = false;                                      // held to the table's depth (see above)
  std::vector<double> depth_profile_m;                       // scratch: the depth sent to the DEM
  std::vector<double> dem_held_depth_m;                      // scratch: the tip's depth below the mean surface
  double thrust_dem_N_per_m = 0, thrust_dem_stderr_N_per_m = 0;  // scratch: the DEM's mean thrust
  double wall_seconds = 0;
};

DemCheckSpec read_dem_check(const Config& c, std::size_t cutter_count);

/// Runs the DEM for each named cutter. `shares`, `widths`, `radii` are the bit model's per-cutter
/// figures; `table` the table the bit model read (for the quasi-static estimates).
std::vector<DemCheckCutter> run_dem_check(const DemCheckSpec& spec, const drillstring::DrillResult& drill,
                                          const std::vector<double>& shares, const std::vector<double>& widths,
                                          const std::vector<double>& radii, double bhp, const SurrogateTable& table,
                                          int threads);

void write_dem_check(const std::filesystem::path& results_h5_dir, const std::vector<DemCheckCutter>& cutters);
void summarise_dem_check(Summary& s, const std::vector<DemCheckCutter>& cutters);

}  // namespace drillsim::app
