#include "cutter_dem/sweep/sweep_plan.hpp"


#include "core/random.hpp"

namespace drillsim::dem {

std::size_t SweepPlan::point_count() const {
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.size();
  return n;
}

std::uint64_t realisation_seed(const SweepPlan& plan, int s) {
  return Random::derive(plan.base_seed, static_cast<std::uint64_t>(s));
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
      r.seed = realisation_seed(plan, s);
      r.coords = coords;
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

}  // namespace drillsim::dem
