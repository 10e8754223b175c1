#include "core/scratch_inversion.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace drillsim {
namespace {

// A pool of adjacent scratches: sums, so that merging two pools is adding them.
struct Pool {
  double n = 0, d = 0, fv = 0, fh = 0, fv_se2 = 0, fh_se2 = 0;
  double mean_fv() const { return fv / n; }
  void add(const Pool& o) {
    n += o.n;
    d += o.d;
    fv += o.fv;
    fh += o.fh;
    fv_se2 += o.fv_se2;
    fh_se2 += o.fh_se2;
  }
  // The mean of n scratches has the standard error sqrt(Σ se²) / n.
  ScratchPoint knot() const {
    return {d / n, fv / n, std::sqrt(fv_se2) / n, fh / n, std::sqrt(fh_se2) / n};
  }
};

double lerp(double a, double b, double t) { return a + t * (b - a); }

}  // namespace

ScratchKnots monotone_knots(std::vector<ScratchPoint> points) {
  std::erase_if(points, [](const ScratchPoint& p) {
    return !std::isfinite(p.depth_m) || !std::isfinite(p.thrust_N_per_m) ||
           !std::isfinite(p.horizontal_force_N_per_m);
  });
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.depth_m < b.depth_m; });
  // Pool adjacent violators: each new scratch is a pool; while the last pool does not rise above
  // the one before it, the two merge (ties merge too, so the knots rise strictly).
  std::vector<Pool> pools;
  for (const ScratchPoint& p : points) {
    pools.push_back({1, p.depth_m, p.thrust_N_per_m, p.horizontal_force_N_per_m,
                     p.thrust_stderr_N_per_m * p.thrust_stderr_N_per_m,
                     p.horizontal_force_stderr_N_per_m * p.horizontal_force_stderr_N_per_m});
    while (pools.size() > 1 && pools.back().mean_fv() <= pools[pools.size() - 2].mean_fv()) {
      const Pool last = pools.back();
      pools.pop_back();
      pools.back().add(last);
    }
  }
  ScratchKnots out;
  for (const Pool& p : pools) {
    if (p.mean_fv() <= 0) continue;  // at or below the origin's force
    out.knots.push_back(p.knot());
    if (p.n > 1) out.pooled += static_cast<int>(p.n);
  }
  return out;
}

const char* to_string(BelowShallowest r) { return r == BelowShallowest::extend ? "extend" : "origin"; }

InvertedPoint invert_at_force(const ScratchKnots& k, double f, BelowShallowest below) {
  InvertedPoint out;
  if (k.knots.empty()) {
    out.reason = "no scratch of this column has a positive thrust";
    return out;
  }
  const ScratchPoint& deepest = k.knots.back();
  if (f > deepest.thrust_N_per_m) {
    out.ok = true;
    out.above_deepest = true;
    out.depth_m = deepest.depth_m;
    out.depth_stderr_m = 0.0;  // not an estimate of the depth at f: a bound, said by above_deepest
    out.horizontal_force_N_per_m = deepest.horizontal_force_N_per_m;
    out.horizontal_force_stderr_N_per_m = deepest.horizontal_force_stderr_N_per_m;
    return out;
  }
  const ScratchPoint& first = k.knots.front();
  if (f < first.thrust_N_per_m && below == BelowShallowest::extend && k.knots.size() >= 2) {
    // The two shallowest knots' line, continued down (decision 104).
    const ScratchPoint& second = k.knots[1];
    const double slope = (second.thrust_N_per_m - first.thrust_N_per_m) / (second.depth_m - first.depth_m);
    const double t_zero = first.thrust_N_per_m - slope * first.depth_m;  // T* (N/m), zero depth
    if (t_zero > 0) {
      out.ok = true;
      out.below_shallowest = true;
      // F_h along the same line, as a function of the thrust.
      auto fh_at = [&](double thrust) {
        const double u = (thrust - first.thrust_N_per_m) / (second.thrust_N_per_m - first.thrust_N_per_m);
        return std::max(0.0, lerp(first.horizontal_force_N_per_m, second.horizontal_force_N_per_m, u));
      };
      if (f <= t_zero) {  // riding: no depth, friction
        out.depth_m = 0.0;
        out.horizontal_force_N_per_m = f * fh_at(t_zero) / t_zero;
      } else {
        out.depth_m = first.depth_m + (f - first.thrust_N_per_m) / slope;
        out.horizontal_force_N_per_m = fh_at(f);
      }
      out.depth_stderr_m = first.thrust_stderr_N_per_m / slope;
      out.horizontal_force_stderr_N_per_m = first.horizontal_force_stderr_N_per_m;
      return out;
    }
  }
  const ScratchPoint origin{};  // F = 0 at d = 0, exactly
  std::size_t i = 0;
  while (k.knots[i].thrust_N_per_m < f) ++i;  // the first knot at or above f (exists: f <= deepest)
  const ScratchPoint& lo = i == 0 ? origin : k.knots[i - 1];
  const ScratchPoint& hi = k.knots[i];
  const double dfv = hi.thrust_N_per_m - lo.thrust_N_per_m;  // > 0: knots rise strictly
  const double t = (f - lo.thrust_N_per_m) / dfv;
  const double slope = dfv / (hi.depth_m - lo.depth_m);  // dT/dd, N/m per m
  out.ok = true;
  out.below_shallowest = f < k.knots.front().thrust_N_per_m;  // at the knot itself: the scratch
  out.depth_m = lerp(lo.depth_m, hi.depth_m, t);
  out.depth_stderr_m = lerp(lo.thrust_stderr_N_per_m, hi.thrust_stderr_N_per_m, t) / slope;
  out.horizontal_force_N_per_m = lerp(lo.horizontal_force_N_per_m, hi.horizontal_force_N_per_m, t);
  out.horizontal_force_stderr_N_per_m =
      lerp(lo.horizontal_force_stderr_N_per_m, hi.horizontal_force_stderr_N_per_m, t);
  return out;
}

}  // namespace drillsim
