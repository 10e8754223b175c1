#pragma once
// A force-indexed table column from scratches (docs/surrogate_table.md, "A table made from
// scratches"; decision 102). The table the bit model reads gives the depth of cut and the
// horizontal force at a thrust F (the downward force on the cutter); a scratch gives the thrust T
// and the horizontal force at a depth d (T = the rock's upward push plus the fluid pressure's push
// on the cutter, CutFigures::mean_thrust_N_per_m). Along one column of the grid (one speed, one
// pressure) the scratches' T(d) is turned into d(F) by:
//
//   1. monotone regression: T must not fall as d grows (a deeper cut of the same rock cannot need
//      less thrust; a fall between two depths is specimen scatter). Adjacent violators are pooled
//      (the pool-adjacent-violators algorithm, Barlow et al. 1972, equal weights): a pool stands as
//      one knot at its mean depth with its mean forces, so the knots rise strictly;
//   2. below the shallowest knot, one of two stated rules (an assumption either way, flagged on
//      every value it gives; decision 104):
//      `extend` (the default): the line through the two shallowest knots, continued down to zero
//        depth at the thrust T* = T_1 − d_1 (T_2 − T_1)/(d_2 − d_1); below T* the cutter rides on
//        the rock (d = 0) with F_h = F · F_h(T*)/T* (friction). The model's own trend: at pressure
//        the scratches' thrust has an offset (Detournay & Defourny 1992's form F = F_0 + ζ ε w d,
//        whose F_0 is carried there by a wear flat, here by the crushed bed the pressure holds
//        under the cutter). With one knot, or T* <= 0, the origin rule;
//      `origin`: T = 0 at d = 0 and T linear in d up to the shallowest knot, the sharp cutter's
//        ductile law (F_v = ζ ε w d);
//   3. linear interpolation between knots, inverted: at F, d and F_h from the two knots that
//      bracket F. Standard errors: F_h's interpolated between the knots; d's is T's interpolated
//      standard error over the local slope dT/dd.
//
// A force above the highest knot (the deepest scratch's T, after pooling) is beyond the sweep: the
// cutter would cut deeper than any scratch says. The point holds the deepest knot's depth and F_h
// (a lower bound on the depth; nothing is extrapolated) and says so (`above_deepest`), so that the
// bit model can count the look-ups that read it (decision 103).
#include <optional>
#include <string>
#include <vector>

namespace drillsim {

/// One scratch's figures at depth d (SI, per unit width).
struct ScratchPoint {
  double depth_m = 0;
  double thrust_N_per_m = 0, thrust_stderr_N_per_m = 0;
  double horizontal_force_N_per_m = 0, horizontal_force_stderr_N_per_m = 0;
};

/// The column's knots after the monotone regression (the origin not included), and how many of
/// the scratches were pooled with a neighbour.
struct ScratchKnots {
  std::vector<ScratchPoint> knots;  // strictly rising depth and thrust
  int pooled = 0;                   // scratches merged into a pool of two or more
};

/// The monotone knots of one column's scratches (any order; NaN points are left out). Knots whose
/// pooled thrust is not above zero are dropped (the origin is below them).
ScratchKnots monotone_knots(std::vector<ScratchPoint> points);

/// What the column says at a thrust: the depth and horizontal force with their standard
/// errors, or (no value) the reason there is none.
struct InvertedPoint {
  bool ok = false;
  std::string reason;               // when !ok
  double depth_m = 0, depth_stderr_m = 0;
  double horizontal_force_N_per_m = 0, horizontal_force_stderr_N_per_m = 0;
  bool below_shallowest = false;    // between the origin and the shallowest knot: the assumed line, not a scratch
  bool above_deepest = false;       // above the deepest knot: its values held (the cutter would cut deeper)
};

enum class BelowShallowest { extend, origin };
const char* to_string(BelowShallowest r);

/// d(F) and F_h(F) at F > 0 on the knots; not ok only when there is no knot.
InvertedPoint invert_at_force(const ScratchKnots& k, double thrust_N_per_m,
                              BelowShallowest below = BelowShallowest::extend);

}  // namespace drillsim
