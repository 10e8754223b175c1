#pragma once
// What a swinging WOB reads of a table made from scratches (issue #13 item 2). The nominal point's
// counts (bit_notes.hpp) say where the mean WOB reads the table; with a VARD tool the WOB at the bit
// swings by its peak-to-peak, and its trough and peak may read the table's ends — below the shallowest
// scratch, where a stated rule extrapolates (decision 104), or above the deepest, where the table holds
// that scratch's depth (a lower bound) — which the VARD gain then reads as much as the scratches.
// The bit model is evaluated at the trough and at the peak with the run's cutter shares (decision 118).
#include <optional>
#include <string>

#include "app/coupling/bit_model_bit.hpp"
#include "core/summary.hpp"
#include "drillstring/drill_figures.hpp"

namespace drillsim::app {

struct SwingCoverage {
  double wob_trough = 0, wob_peak = 0;          // N: mean ∓ half the peak-to-peak over the steady window
  double below_shallowest_work_fraction = 0;    // at the trough: share of the bit's work read below the scratches
  double above_deepest_work_fraction = 0;       // at the peak: share read above the deepest scratch (held)
  std::size_t below_shallowest_queries = 0, above_deepest_queries = 0, queries = 0;
  std::string below_rule;                       // the table's rule below its shallowest scratch
};

/// Nothing unless the table is made from scratches and the WOB swings.
std::optional<SwingCoverage> swing_coverage(const BitModelBit& bm, const bit::OperatingPoint& op,
                                            const drillstring::DrillFigures& with_tool);

/// The warning when the trough or the peak reads an end of the scratches (nothing otherwise).
std::optional<std::string> swing_coverage_warning(const SwingCoverage& c);

/// `wob_swing_trough_N`, `wob_swing_peak_N`, `table_below_shallowest_scratch_work_fraction_at_wob_trough`,
/// `table_above_deepest_scratch_work_fraction_at_wob_peak` (and their query counts), and the warning.
void summarise_swing_coverage(Summary& summary, const SwingCoverage& c);

}  // namespace drillsim::app
