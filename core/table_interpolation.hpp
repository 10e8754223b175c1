#pragma once
// Interpolation in a surrogate table, on any subset of its axes.
//
// Two schemes (the "table interpolation" fidelity knob, design/fidelity.md):
//   multilinear     — tensor-product linear interpolation: exact at grid points, linear between
//                     them, continuous, order-preserving; cheap.
//   monotone_cubic  — tensor-product PCHIP: on each axis a piecewise cubic Hermite interpolant whose
//                     node slopes follow Fritsch & Carlson (1980) in the weighted-harmonic-mean form
//                     of Fritsch & Butland (1984) (the scheme of MATLAB `pchip` and SciPy
//                     `PchipInterpolator`, with SciPy's one-sided three-point end slopes). It is C¹,
//                     exact at grid points, and never overshoots: monotone data stay monotone and a
//                     flat stretch stays flat. An axis with two points is linear, one point constant.
// Axes are reduced from the last to the first (for the standard table: BHP, then speed, then force),
// each 1-D step using the values already reduced over the later axes. Multilinear does not depend on
// that order; the cubic scheme does, slightly, and the bit model's fast path uses the same order.
//
// Range: a query outside an axis is an error (SimulationError naming the table, the axis and the
// value) unless clamping is asked for; then the query uses the nearest edge value and is counted,
// per axis. A one-point axis is "in range" only at its point.
//
// Missing cases (failed or pending): a query whose stencil touches one is refused (SimulationError
// naming the case and its reason) or, with MissingCasePolicy::flag, answered by multilinear weights
// renormalised over the present neighbours and counted as flagged.
#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/surrogate_table.hpp"

namespace drillsim {

enum class InterpolationScheme { multilinear, monotone_cubic };
const char* to_string(InterpolationScheme s);
enum class MissingCasePolicy { refuse, flag };

struct InterpolationOptions {
  InterpolationScheme scheme = InterpolationScheme::multilinear;
  bool clamp = false;                                 // clamp out-of-range queries (counted) instead of failing
  MissingCasePolicy missing = MissingCasePolicy::refuse;
};

// ---- one-dimensional building blocks (also used by the bit model's fast path) ---------------

/// Where x falls on a strictly increasing grid: the interval [lo, lo+1] and t in [0, 1]
/// (lo = 0, t = 0 for a one-point grid). `side` is -1 below the grid, +1 above, 0 inside
/// (then t was clamped to the edge).
struct GridPosition {
  std::size_t lo = 0;
  double t = 0.0;
  int side = 0;
};
GridPosition locate(std::span<const double> grid, double x);

/// PCHIP node slopes dy/dx for values y (stride `stride` apart) on `grid` (Fritsch–Butland harmonic
/// mean inside, SciPy's shape-preserving three-point formula at the ends).
void pchip_slopes(std::span<const double> grid, const double* y, std::size_t stride, double* slopes_out);
/// The PCHIP slope at node j alone (uses nodes j-1..j+1, or the end formula).
double pchip_slope_at(std::span<const double> grid, const double* y, std::size_t stride, std::size_t j);

/// Cubic Hermite basis on [x_lo, x_lo + h] at fraction t: value = b[0] y_lo + b[1] y_hi + b[2] m_lo + b[3] m_hi.
struct HermiteBasis {
  double b[4];
  static HermiteBasis at(double t, double h);
};

/// 1-D interpolation of the values y[i*stride] on `grid` at position p.
double interpolate_1d(InterpolationScheme scheme, std::span<const double> grid, const double* y, std::size_t stride,
                      const GridPosition& p);

/// Tensor-product interpolation of a row-major grid (any number of axes) at positions `pos` (one
/// per axis, from locate()), reducing the last axis first — the scheme TableInterpolator uses,
/// for other tabulated responses (the bit's response surface). `grids[a]` are the axis values.
double interpolate_grid(InterpolationScheme scheme, const std::vector<std::span<const double>>& grids,
                        const double* values, std::span<const GridPosition> pos);

// ---- the table interpolator -----------------------------------------------------------------

/// Counts of what the interpolator had to do (readable after any number of queries).
struct InterpolationCounters {
  std::size_t queries = 0;
  std::size_t clamped_queries = 0;             // queries with at least one axis clamped
  std::map<std::string, std::size_t> clamped_by_axis;
  std::size_t flagged_queries = 0;             // queries that touched a missing case (flag policy)
};

class TableInterpolator {
 public:
  /// The table must outlive the interpolator.
  TableInterpolator(const SurrogateTable& table, InterpolationOptions options = {});

  /// A query with one value per axis, in the table's axis order.
  CaseValues at(std::span<const double> point);
  /// A query naming its axes. An axis the query leaves out must have a single point (it is then
  /// used as is); otherwise the query is an InputError naming the axis. Unknown names are errors.
  CaseValues at(const std::map<std::string, double>& named);

  const InterpolationCounters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }
  const SurrogateTable& table() const { return *table_; }
  const InterpolationOptions& options() const { return options_; }

 private:
  std::vector<double> point_from(const std::map<std::string, double>& named) const;
  double reduce(const std::vector<double>& field, std::size_t axis, std::size_t offset) const;
  [[noreturn]] void refuse_missing(std::span<const double> point) const;
  CaseValues flagged(std::span<const double> point);

  const SurrogateTable* table_;
  InterpolationOptions options_;
  InterpolationCounters counters_;
  std::vector<GridPosition> pos_;  // per axis, for the query being answered
};

/// A table with the `pinned` axes fixed at the given values (interpolated with `options`) and
/// removed: "interpolation on a subset of the axes". Force and speed cannot be pinned. The result's
/// cases inherit done/failed from the values (a point is failed when its interpolant touched a
/// missing case), and its recipe notes the pinning.
SurrogateTable pin_axes(const SurrogateTable& table, const std::map<std::string, double>& pinned,
                        InterpolationOptions options = {});

}  // namespace drillsim
