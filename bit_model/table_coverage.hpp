#pragma once
// What a scene will ask of its surrogate tables, and whether they cover it (issue #13 item 1,
// `drillsim info SCENE.yaml`; decision 72). From the layout and the operating points alone — no
// table look-up — each sweep of a cutter reading table t asks (bit_model.hpp, cutter_table.hpp)
//     f = s F_i / w        force per unit width (N/m): share s (1, or ½ for a half-cutter), the
//                          cutter's force F_i, the sweep's width w
//     V = |ω| ρ̄_k          cutter speed (m/s) on every ring k the sweep touches, ω = 2πN/60
//     P                    the bottomhole pressure (Pa)
// with F_i the as-loaded share of the WOB, or the settled share (settled_share.hpp: a settled solve
// per point, the only evaluation this needs; milliseconds each).
//
// Each axis is then inside the table, or below / above it by how much, and the model does there
// what cutter_table.hpp says: a force below the lowest F_0 reads the line from the origin (no force,
// no cut: extrapolated, not clamped); a speed below the table reads the lowest speed (clamped and
// counted; an error with `low_speed: error`); a force or speed above the table and a BHP outside it
// are clamped and counted with `clamp: true`, an error otherwise.
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bit_model/bit_model.hpp"

namespace drillsim::bit {

struct QueryRange {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  void add(double v);
  void add(const QueryRange& r);
  bool empty() const { return !(min <= max); }
};

/// What one table is asked, over all the points added.
struct TableQueries {
  QueryRange force_per_width;  // N/m
  QueryRange speed;            // m/s
  QueryRange bhp;              // Pa
  std::size_t cutters = 0;     // layout cutters reading the table (of the last layout added)
};

/// Adds what the cutter forces `forces` (N, one per layout cutter) at `rpm` (rev/min) and `bhp` (Pa)
/// ask of each of the model's tables; `per_table` is resized to the model's table count.
void add_queries(const BitModel& model, std::span<const double> forces, double rpm, double bhp,
                 std::vector<TableQueries>& per_table);

/// The same over the corners of a WOB × rpm × BHP range (N, rev/min, Pa): the as-loaded share is
/// linear in the WOB, so the corners bound every point between them. With `settled`, the settled
/// share is solved at each corner with a WOB > 0 as well (it may load some cutters far above the
/// as-loaded share). Returns the settled solves that failed, as sentences (none: empty).
std::vector<std::string> add_range_queries(BitModel& model, const QueryRange& wob, const QueryRange& rpm,
                                           const QueryRange& bhp, bool settled, std::vector<TableQueries>& per_table);

/// One axis asked against one table.
struct AxisCoverage {
  std::string axis;          // the table's axis name (table_axis::force, ...)
  QueryRange asked;
  bool tabulated = true;     // false: the table has no such axis (a BHP-free table: one value for all)
  double table_min = 0, table_max = 0;
  double below_by = 0;       // table_min − asked.min when the scene asks below the table, else 0
  double above_by = 0;       // asked.max − table_max when above, else 0
  bool below_clamped = false, above_clamped = false;  // those look-ups are clamped (counted)
  bool below_error = false, above_error = false;      // those look-ups stop the run
};

struct TableCoverage {
  std::string table_name;
  std::size_t cutters = 0;
  TableRangePolicy policy;  // the model's range rules the verdicts follow
  AxisCoverage force, speed, bhp;
  // A table made from scratches: the range over its columns of the shallowest scratch's thrust (N/m),
  // below which its values are the origin's line.
  std::optional<QueryRange> shallowest_thrust;
  std::optional<QueryRange> deepest_thrust;
  std::string below_rule;  // the table's rule below the shallowest scratch  // and of the deepest, above which it holds that scratch's values
  bool any_clamped() const;
  bool any_error() const;
};

/// The coverage of `table` for `asked` under the model's range policy.
TableCoverage table_coverage(const CutterTable& table, const TableQueries& asked, const TableRangePolicy& policy);

/// The account `drillsim info` prints for one table: a line per axis (asked range, table range,
/// inside / below by / above by, what the model does there) and the one-line verdict.
std::vector<std::string> coverage_lines(const TableCoverage& c);
/// The verdict alone: "clamped look-ups: none", "clamped look-ups: yes (speed below the table)", or
/// that the run stops (a look-up outside the table where clamping is not allowed).
std::string coverage_verdict(const TableCoverage& c);

/// A range of operating points a scene runs: the corners of WOB (N) × rpm × BHP (Pa), under the
/// as-loaded share or also the settled one, and what it is ("the sweep", "the response surface").
struct QueryPlan {
  QueryRange wob, rpm, bhp;
  bool settled = false;
  std::string what;
};

/// The whole account for one layout: what each plan asks, then per table the coverage lines
/// (indented), and any settled solve that failed. `settled` solves run on `model` (milliseconds).
std::vector<std::string> coverage_report(BitModel& model, const std::vector<QueryPlan>& plans);

}  // namespace drillsim::bit
