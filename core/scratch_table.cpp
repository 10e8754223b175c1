#include "core/scratch_table.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/hash.hpp"

namespace drillsim {

std::optional<BelowShallowest> below_shallowest_from(const std::string& name) {
  if (name == "extend") return BelowShallowest::extend;
  if (name == "origin") return BelowShallowest::origin;
  return std::nullopt;
}

void invert_scratch_columns(SurrogateTable& table, BelowShallowest rule, const std::vector<std::string>& column_notes) {
  if (!table.scratch_source) throw std::logic_error("invert_scratch_columns: the table keeps no scratches");
  ScratchSource& src = *table.scratch_source;
  const std::size_t nd = src.depth_m.size(), nf = table.axes().front().size();
  const std::size_t columns = table.case_count() / nf;  // [force, rest] row-major: case (j, c) is j * columns + c
  const double nan = std::nan("");
  src.pooled.assign(columns, 0);
  src.knot_thrust_min_N_per_m.assign(columns, nan);
  src.knot_thrust_max_N_per_m.assign(columns, nan);
  src.below_shallowest_rule = to_string(rule);
  for (std::size_t c = 0; c < columns; ++c) {
    std::vector<ScratchPoint> points;
    for (std::size_t i = 0; i < nd; ++i) {
      const std::size_t p = i * columns + c;  // [depth, rest]
      points.push_back({src.depth_m[i], src.thrust_N_per_m[p], src.thrust_std_N_per_m[p],
                        src.horizontal_force_N_per_m[p], src.horizontal_force_std_N_per_m[p]});
    }
    const ScratchKnots knots = monotone_knots(points);  // NaN (failed) scratches are left out
    src.pooled[c] = knots.pooled;
    if (!knots.knots.empty()) {
      src.knot_thrust_min_N_per_m[c] = knots.knots.front().thrust_N_per_m;
      src.knot_thrust_max_N_per_m[c] = knots.knots.back().thrust_N_per_m;
    }
    if (table.case_info(c).status == CaseStatus::pending) continue;  // a column not yet swept stays pending
    const std::string extra = c < column_notes.size() ? column_notes[c] : std::string();
    for (std::size_t j = 0; j < nf; ++j) {
      const std::size_t flat = j * columns + c;
      const InvertedPoint q = invert_at_force(knots, table.axes().front().values[j], rule);
      TableCase info = table.case_info(flat);
      if (!q.ok) {
        info.status = CaseStatus::failed;
        info.failure_reason = extra.empty() ? q.reason : q.reason + "; " + extra;
        info.note.clear();
        table.set_failed(flat, info);
        continue;
      }
      std::string note;
      if (q.above_deepest)
        note = fmt::format("above the deepest scratch's thrust ({:.4g} N/m at d = {:.4g} m): its depth and F_h held, a "
                           "lower bound (the cutter would cut deeper)", knots.knots.back().thrust_N_per_m,
                           knots.knots.back().depth_m);
      if (q.below_shallowest)
        note = fmt::format("below the shallowest scratch (thrust {:.4g} N/m at d = {:.4g} m): {}, not measured",
                           knots.knots.front().thrust_N_per_m, knots.knots.front().depth_m,
                           rule == BelowShallowest::extend && knots.knots.size() >= 2
                               ? "the line through the two shallowest scratches continued (rule extend), or the "
                                 "origin's line where it would not reach zero depth"
                               : "the line from the origin (rule origin)");
      if (!extra.empty()) note += (note.empty() ? "" : "; ") + extra;
      info.status = CaseStatus::done;
      info.failure_reason.clear();
      info.note = note;
      table.set_case(flat,
                     CaseValues{q.depth_m, q.depth_stderr_m, q.horizontal_force_N_per_m, q.horizontal_force_stderr_N_per_m},
                     info);
    }
  }
}

SurrogateTable with_below_shallowest_rule(const SurrogateTable& table, BelowShallowest rule) {
  if (!table.scratch_source) return table;
  SurrogateTable t = table;
  invert_scratch_columns(t, rule);
  t.recipe_hash = recipe_hash(table.recipe_hash + fmt::format(" below the shallowest scratch: {}", to_string(rule)));
  return t;
}

SurrogateTable reinverted_at(const SurrogateTable& table, const std::vector<double>& forces, BelowShallowest rule) {
  if (!table.scratch_source) throw std::logic_error("reinverted_at: the table keeps no scratches");
  std::vector<TableAxis> axes = table.axes();
  axes.front().values = forces;
  SurrogateTable t(axes);
  t.code_version = table.code_version;  // the scratches' DEM code; the rest says who re-inverted them
  t.reproduced_by = table.reproduced_by;
  t.scratch_source = table.scratch_source;
  const ScratchSource& src = *t.scratch_source;
  const std::size_t columns = table.case_count() / table.axes().front().size();
  std::vector<std::string> notes(columns);
  for (std::size_t c = 0; c < columns; ++c) {
    for (std::size_t i = 0; i < src.depth_m.size(); ++i)
      if (!std::isfinite(src.thrust_N_per_m[i * columns + c]))
        notes[c] += fmt::format("{}scratch at d = {:g} m failed", notes[c].empty() ? "" : "; ", src.depth_m[i]);
    TableCase column = table.case_info(c);  // the column's account (seeds, cost) is on each of its cases
    if (column.status == CaseStatus::pending) continue;
    column.status = CaseStatus::failed;  // until invert_scratch_columns sets the values
    column.note.clear();
    column.failure_reason.clear();
    for (std::size_t j = 0; j < forces.size(); ++j) t.set_failed(j * columns + c, column);
  }
  invert_scratch_columns(t, rule, notes);
  return t;
}

}  // namespace drillsim
