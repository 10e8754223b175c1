#pragma once
// What a run says about the bit beyond its headline figures, in numbers a drilling engineer can act
// on (issue #13 items 2, 3, 8): where the table was read outside its range and how much of the
// bit's work that touches; a bit below the table's cut threshold said as such instead of ROP 0 and
// MSE ∞; and the plausibility figures with the range drilling practice expects:
//
//   MSE / UCS and MSE / CCS(BHP)   CCS = UCS + BHP (1 + sin φ)/(1 − sin φ)   (Mohr–Coulomb, BHP as the
//                                  confining stress: pore pressure is not modelled)
//                                  Teale (1965): MSE ≈ CCS at ~100 % efficiency; field bits run at
//                                  30–40 % (as usually quoted), MSE ≈ 2.5–3.5 × CCS
//   μ = 3 TOB / (WOB D)            the bit-specific coefficient of sliding friction (Pessier & Fear
//                                  1992, as usually quoted: 0.2–0.6 for PDC bits)
//   depth of cut per revolution    ROP / (N/60)
//   depth of cut per cutter pass   against the table's smallest grain radius R_min: a depth below it
//                                  is below what the DEM resolves; below kResolvedDepthInGrains R_min
//                                  the table's forces still change with its grain size
//
// `notes_for_point` fills summary keys and gives the sentences to print and to list under
// `warnings`. The same function serves the bit scene (its nominal point) and the drill scene (the
// string's mean figures with the bit model's nominal point).
#include <optional>
#include <string>
#include <vector>

#include "bit_model/bit_model.hpp"
#include "core/summary.hpp"

namespace drillsim::bit {

/// The rock's strength, for the plausibility figures (scene key `rock:`; none: those figures are n/a).
struct RockStrength {
  std::optional<double> ucs;             // Pa, unconfined compressive strength
  double friction_angle = 0.5235987756;  // rad (30°), internal friction angle φ for the confined strength
};

/// The smallest grain radius of the DEM that made `table` (its recipe's "rmin"), when it says.
std::optional<double> table_grain_radius(const SurrogateTable& table);

/// A ratio for a report: the value, or "n/a (why)" when the denominator is zero, not finite or
/// (for a rate) too small to mean anything.
std::string ratio_text(double numerator, double denominator, const std::string& format, const std::string& why_na);

/// Below this ROP a bit is said not to drill: ratios over it are n/a (m/s; 0.001 m/h).
inline constexpr double no_drilling_rop = 1e-3 / 3600.0;

/// The figures of one operating point, as measured (bit scene: the model's nominal point; drill
/// scene: the string's means) — the inputs of the notes.
struct PointFigures {
  double wob = 0;   // N
  double rpm = 0;   // rev/min
  double bhp = 0;   // Pa
  double rop = 0;   // m/s
  double tob = 0;   // N m
  double mse = 0;   // Pa (infinite or NaN when the bit does not drill)
  std::string counts_scope = "at the nominal point";  // what the look-up counts cover, for the warning
};

struct BitNotes {
  std::vector<std::string> lines;     // the report's plausibility and threshold lines
  std::vector<std::string> warnings;  // what the run noticed, for `warnings` and stderr
};

/// Summary keys (`table_clamped_*`, `table_cut_threshold_N_per_m`, `cutters_below_cut_threshold`,
/// `below_cut_threshold`, `mse_over_ucs`, `mse_over_confined_strength`, `rock_confined_strength_Pa`,
/// `bit_friction_coefficient`, `depth_of_cut_per_rev_m`, `depth_of_cut_per_pass_m`,
/// `table_grain_radius_m`) and the notes for `state` (the bit model at `op` under the share used).
/// `counts` are the table look-ups to report (the point's own, or a whole sweep's).
BitNotes notes_for_point(BitModel& model, const OperatingPoint& op, const BitState& state,
                         const TableQueryCounts& counts, const PointFigures& figures, const RockStrength& rock,
                         Summary& summary);

}  // namespace drillsim::bit
