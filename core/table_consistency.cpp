#include "core/table_consistency.hpp"

#include <cmath>

namespace drillsim {

ConsistencyReport check_table_consistency(const SurrogateTable& table) {
  ConsistencyReport report;
  struct Trend {
    const char* axis;
    double expected_sign;  // +1: depth should not fall along the axis; -1: should not rise
    const char* law;
  };
  const Trend trends[] = {{table_axis::force, +1.0, "cut depth falls as force rises"},
                          {table_axis::bhp, -1.0, "cut depth rises as BHP rises"}};
  const auto& d = table.cut_depth();
  const auto& s = table.cut_depth_std();
  for (const Trend& tr : trends) {
    const auto a = table.axis_index(tr.axis);
    if (!a || table.axes()[*a].size() < 2) continue;
    const std::size_t stride = table.stride(*a);
    const std::size_t n = table.axes()[*a].size();
    for (std::size_t flat = 0; flat < table.case_count(); ++flat) {
      if ((flat / stride) % n == n - 1) continue;  // the last point along the axis has no neighbour above
      const std::size_t next = flat + stride;
      if (table.is_missing(flat) || table.is_missing(next)) continue;
      ++report.pairs_checked;
      const double change = d[next] - d[flat];
      const double se = std::sqrt(s[flat] * s[flat] + s[next] * s[next]);
      // A hair of rounding is not a violation even in a table without spread (a synthetic one).
      const double noise = std::max(se, 1e-12 * std::max(std::abs(d[flat]), std::abs(d[next])));
      if (tr.expected_sign * change < -noise) report.violations.push_back({tr.law, flat, next, change, se});
    }
  }
  return report;
}

}  // namespace drillsim
