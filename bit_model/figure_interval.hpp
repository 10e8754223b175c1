#pragma once
// The table's seed spread and its interpolation error carried to the bit's figures as an interval
// (issue #13 item 4; decisions 59-61; docs/bit_model.md "Intervals").
//
// A table stores, per case, the mean cut depth C̄ and horizontal force F̄_H with their standard errors
// s_C, s_H (sample spread over seeds / √R, or the batch-means error of one seed: surrogate_table.md).
// The figures are evaluated again on two tables moved by k standard errors in opposite directions for
// depth and force:
//
//   slow corner: C̄ − k s_C, F̄_H + k s_H    (less rock per pass, more drag: lowest ROP, highest TOB and MSE)
//   fast corner: C̄ + k s_C, F̄_H − k s_H    (highest ROP, lowest TOB and MSE)
//
// ROP depends on C̄ only and TOB on F̄_H only, so these two corners hold the extremes of ROP, TOB and
// MSE ∝ TOB/ROP over all four (±, ±) corners; moving both the same way (shifted_by_spread) would
// leave MSE's interval empty for a table whose depth and force errors are proportional.
// The interpolation error e = |x(other scheme) − x| (multilinear vs monotone cubic, on the central
// table) is added on both sides of ROP and TOB, [min − e, max + e]; MSE and the VARD gain, ratios, take
// the min/max over every evaluation (IntervalKind).
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "bit_model/bit_model.hpp"
#include "bit_model/operating_point.hpp"
#include "core/surrogate_table.hpp"

namespace drillsim::bit {

/// `model.interval: {spread_k: 1, interpolation: true}` (or `model.interval: none`).
struct IntervalOptions {
  bool enabled = true;
  double spread_k = 1.0;       // standard errors of the table's mean each way (1: about a 68 % interval)
  bool interpolation = true;   // add the multilinear-vs-monotone-cubic difference on both sides
};

/// The table with every done case's depth moved by k_depth of its standard error and its horizontal
/// force by k_force of its own (spreads kept; missing cases stay missing). The recipe hash says the
/// shift.
SurrogateTable shifted_table(const SurrogateTable& table, double k_depth, double k_force);
std::vector<TableSpec> shifted_tables(std::vector<TableSpec> tables, double k_depth, double k_force);

struct SpreadCorner {
  double k_depth = 0, k_force = 0;
};
/// The slow corner (−k, +k) and the fast corner (+k, −k).
std::array<SpreadCorner, 2> spread_corners(double k);

/// Tables made from scratches read under the other rule below their shallowest scratch (decision 104:
/// an assumption, so its effect belongs in the interval); nothing when no table is made from scratches.
std::optional<std::vector<TableSpec>> other_scratch_rule_tables(const std::vector<TableSpec>& tables);

/// The other interpolation scheme (for the interpolation error).
InterpolationScheme other_scheme(InterpolationScheme s);

struct FigureInterval {
  double central = 0, low = 0, high = 0;
  double spread_low = 0, spread_high = 0;  // the seed spread's part alone: min/max over central and corners
  double interpolation_error = 0;          // |x(other scheme) − x|, 0 when not evaluated
};

/// How the interpolation error enters: for a figure the table gives directly (ROP from depths, TOB from
/// drags) it is added on both sides, [min(central, corners) − e, max(…) + e]; for a derived ratio (MSE ∝
/// TOB/ROP, the VARD gain) the interval is the min/max over every evaluation, the other scheme's
/// included — a ratio's error is not symmetric (a ROP near zero sends MSE up, never below zero).
enum class IntervalKind { primary, derived };

/// e = |other − central|. The low end is kept at or above 0 (every figure carried is non-negative) when
/// the evaluations are. An infinite evaluation (an MSE where a corner removes no rock) makes that side
/// infinite; a central value that is not finite (no figure) or a NaN evaluation makes the interval NaN: "n/a".
FigureInterval figure_interval(double central, std::span<const double> corners, std::optional<double> other,
                               IntervalKind kind = IntervalKind::primary);

/// "6.1 m/h [5.2, 7.0]"-style text: `value_fmt` formats each number after `scale`; a bound that is
/// not finite prints "n/a".
std::string interval_text(const FigureInterval& iv, double scale, const char* value_fmt, const char* unit);

/// The bit scene's headline figures at one point with their intervals: the point evaluated again on
/// the slow and fast corner tables (same layout, options, share rule) and, with `interpolation`, on
/// the central table with the other scheme. `central` is the scene's own evaluation of the point.
struct PointIntervals {
  FigureInterval rop, tob, mse_rotary, mse_teale;                  // as loaded: m/s, N m, Pa, Pa
  std::optional<FigureInterval> settled_rop, settled_tob, settled_mse_teale;
  std::size_t evaluations = 0;                                     // extra evaluations of the point
};
PointIntervals point_intervals(const BitLayout& layout, const std::vector<TableSpec>& tables,
                               const BitModelOptions& options, const PointReport& central, bool settled,
                               const IntervalOptions& interval);

}  // namespace drillsim::bit
