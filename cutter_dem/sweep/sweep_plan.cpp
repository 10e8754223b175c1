#include "cutter_dem/sweep/sweep_plan.hpp"

#include <cmath>
#include <stdexcept>

#include "core/random.hpp"

namespace drillsim::dem {

std::size_t SweepPlan::point_count() const {
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.size();
  return n;
}

std::vector<SweepRun> enumerate_runs(const SweepPlan& plan) {
  std::vector<SweepRun> runs;
  const std::size_t points = plan.point_count();
  runs.reserve(plan.run_count());
  for (std::size_t p = 0; p < points; ++p) {
    // Row-major decomposition of the point index over the axes (last axis fastest).
    std::vector<double> coords(plan.axes.size());
    std::size_t rest = p;
    for (std::size_t a = plan.axes.size(); a-- > 0;) {
      const std::size_t n = plan.axes[a].size();
      coords[a] = plan.axes[a].values[rest % n];
      rest /= n;
    }
    for (int s = 0; s < plan.realisations; ++s) {
      SweepRun r;
      r.point = p;
      r.realisation = s;
      r.index = p * static_cast<std::size_t>(plan.realisations) + static_cast<std::size_t>(s);
      r.seed = Random::derive(plan.base_seed, static_cast<std::uint64_t>(s));
      r.coords = coords;
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

std::vector<double> spaced_values(double from, double to, int points, bool log_spacing) {
  if (points < 1) throw std::invalid_argument("spaced_values: points must be >= 1");
  if (points == 1) return {from};
  if (log_spacing && !(from > 0 && to > 0)) throw std::invalid_argument("spaced_values: log spacing needs positive ends");
  std::vector<double> v(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    const double w = static_cast<double>(i) / (points - 1);
    v[static_cast<std::size_t>(i)] =
        log_spacing ? std::exp(std::log(from) + w * (std::log(to) - std::log(from))) : from + w * (to - from);
  }
  v.front() = from;  // exact ends, whatever the rounding
  v.back() = to;
  return v;
}

}  // namespace drillsim::dem
