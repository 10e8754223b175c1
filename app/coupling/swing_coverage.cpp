#include "app/coupling/swing_coverage.hpp"

#include <algorithm>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace drillsim::app {

std::optional<SwingCoverage> swing_coverage(const BitModelBit& bm, const bit::OperatingPoint& op,
                                            const drillstring::DrillFigures& with_tool) {
  const auto& source = bm.model->table(0).table().scratch_source;
  if (!source || !(with_tool.wob_peak_to_peak > 0)) return std::nullopt;
  SwingCoverage c;
  c.below_rule = source->below_shallowest_rule;
  c.wob_trough = std::max(0.0, with_tool.wob_mean - 0.5 * with_tool.wob_peak_to_peak);
  c.wob_peak = with_tool.wob_mean + 0.5 * with_tool.wob_peak_to_peak;
  const auto counts_at = [&](double wob) {
    bit::OperatingPoint at = op;
    at.wob = wob;
    std::vector<double> forces(bm.shares.size());
    for (std::size_t i = 0; i < forces.size(); ++i) forces[i] = bm.shares[i] * wob;
    return bm.model->evaluate(at, forces).counts;
  };
  const bit::TableQueryCounts low = counts_at(c.wob_trough), high = counts_at(c.wob_peak);
  c.below_shallowest_queries = low.below_scratch_queries;
  c.below_shallowest_work_fraction = std::min(1.0, low.below_scratch_work_fraction());
  c.above_deepest_queries = high.above_scratch_queries;
  c.above_deepest_work_fraction = std::min(1.0, high.above_scratch_work_fraction());
  c.queries = high.queries;
  return c;
}

std::optional<std::string> swing_coverage_warning(const SwingCoverage& c) {
  if (c.below_shallowest_queries == 0 && c.above_deepest_queries == 0) return std::nullopt;
  std::vector<std::string> ends;
  if (c.below_shallowest_queries > 0)
    ends.push_back(fmt::format("at its trough {:.0f}% of the bit's work reads below the shallowest scratch (rule '{}', "
                               "an assumption)",
                               100.0 * c.below_shallowest_work_fraction, c.below_rule));
  if (c.above_deepest_queries > 0)
    ends.push_back(fmt::format("at its peak {:.0f}% reads above the deepest scratch (its depth held: a lower bound)",
                               100.0 * c.above_deepest_work_fraction));
  return fmt::format("table ends in the swing: the WOB at the bit swings {:.1f}-{:.1f} kN; {}: the VARD gain reads the "
                     "table's ends, not only its scratches",
                     c.wob_trough / 1e3, c.wob_peak / 1e3, fmt::join(ends, ", and "));
}

void summarise_swing_coverage(Summary& s, const SwingCoverage& c) {
  s.set("wob_swing_trough_N", c.wob_trough);
  s.set("wob_swing_peak_N", c.wob_peak);
  s.set("table_below_shallowest_scratch_queries_at_wob_trough", c.below_shallowest_queries);
  s.set("table_below_shallowest_scratch_work_fraction_at_wob_trough", c.below_shallowest_work_fraction);
  s.set("table_above_deepest_scratch_queries_at_wob_peak", c.above_deepest_queries);
  s.set("table_above_deepest_scratch_work_fraction_at_wob_peak", c.above_deepest_work_fraction);
  if (const auto w = swing_coverage_warning(c)) s.warn(*w);
}

}  // namespace drillsim::app
