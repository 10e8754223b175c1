#include "bit_model/table_coverage.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "bit_model/settled_share.hpp"
#include "core/error.hpp"

namespace drillsim::bit {

void QueryRange::add(double v) {
  min = std::min(min, v);
  max = std::max(max, v);
}

void QueryRange::add(const QueryRange& r) {
  if (r.empty()) return;
  add(r.min);
  add(r.max);
}

void add_queries(const BitModel& model, std::span<const double> forces, double rpm, double bhp,
                 std::vector<TableQueries>& per_table) {
  per_table.resize(model.table_count());
  for (auto& q : per_table) q.cutters = 0;
  for (std::size_t i = 0; i < model.cutter_count(); ++i) ++per_table[model.table_of_cutter(i)].cutters;
  const RingGeometry& g = model.rings();
  const double omega = std::abs(2.0 * 3.14159265358979323846 * rpm / 60.0);  // rad/s
  for (const Sweep& sw : g.sweeps) {
    if (sw.overlap.empty()) continue;
    TableQueries& q = per_table[model.table_of_cutter(sw.cutter)];
    q.force_per_width.add(sw.share * forces[sw.cutter] / sw.width);  // f = s F_i / w
    // V = |ω| ρ̄_k over the rings the sweep touches (ρ̄ rises with k: the ends bound them).
    q.speed.add(omega * g.mid_radius[sw.first_ring]);
    q.speed.add(omega * g.mid_radius[sw.first_ring + sw.overlap.size() - 1]);
    q.bhp.add(bhp);
  }
}

std::vector<std::string> add_range_queries(BitModel& model, const QueryRange& wob, const QueryRange& rpm,
                                           const QueryRange& bhp, bool settled, std::vector<TableQueries>& per_table) {
  std::vector<std::string> failed;
  for (double P : {bhp.min, bhp.max}) {
    for (double N : {rpm.min, rpm.max}) {
      for (double W : {wob.min, wob.max}) {
        add_queries(model, model.as_loaded_forces(W), N, P, per_table);
        if (!settled || !(W > 0)) continue;
        try {
          const SettleResult s = settle_forces(model, {W, N, P});
          add_queries(model, s.forces, N, P, per_table);
        } catch (const std::exception& e) {
          failed.push_back(fmt::format("the settled share at WOB {:.4g} kN, {:.4g} rpm, BHP {:.4g} MPa: {}", W / 1e3, N,
                                       P / 1e6, e.what()));
        }
      }
    }
  }
  return failed;
}

namespace {
AxisCoverage axis_coverage(const std::string& name, const QueryRange& asked, double lo, double hi, bool clamp_below,
                           bool clamp_above, bool extrapolate_below) {
  AxisCoverage a;
  a.axis = name;
  a.asked = asked;
  a.table_min = lo;
  a.table_max = hi;
  if (asked.empty()) return a;
  if (asked.min < lo) {
    a.below_by = lo - asked.min;
    a.below_clamped = !extrapolate_below && clamp_below;
    a.below_error = !extrapolate_below && !clamp_below;
  }
  if (asked.max > hi) {
    a.above_by = asked.max - hi;
    a.above_clamped = clamp_above;
    a.above_error = !clamp_above;
  }
  return a;
}

struct AxisText {
  const char* label;
  const char* unit;
  double scale;  // SI value × scale = the printed value
};

AxisText text_of(const AxisCoverage& a) {
  if (a.axis == table_axis::force) return {"force per width", "MN/m", 1e-6};
  if (a.axis == table_axis::speed) return {"cutter speed", "m/s", 1.0};
  return {"BHP", "MPa", 1e-6};
}

std::string axis_line(const AxisCoverage& a, const TableRangePolicy& policy) {
  const AxisText t = text_of(a);
  const auto v = [&](double x) { return fmt::format("{:.3g}", x * t.scale); };
  if (a.asked.empty()) return fmt::format("{:<16} not asked (no cutter reads this table)", t.label);
  std::string s = fmt::format("{:<16} asked {} .. {} {}, ", t.label, v(a.asked.min), v(a.asked.max), t.unit);
  if (!a.tabulated) return s + "the table has no such axis (every value reads the same)";
  s += fmt::format("table {} .. {} {}: ", v(a.table_min), v(a.table_max), t.unit);
  if (a.below_by == 0 && a.above_by == 0) return s + "inside";
  const bool force = a.axis == table_axis::force, speed = a.axis == table_axis::speed;
  std::string parts;
  if (a.below_by > 0) {
    std::string what;
    if (force) what = "the line from the origin: extrapolated, not clamped";
    else if (speed) what = policy.low_speed_clamp ? "the lowest tabulated speed is read: clamped, counted"
                                                  : "an error: model.low_speed is error";
    else what = policy.clamp ? "the edge is read: clamped, counted" : "an error: model.clamp is false";
    parts = fmt::format("BELOW by {} {} ({})", v(a.below_by), t.unit, what);
  }
  if (a.above_by > 0) {
    const std::string what = policy.clamp ? "the edge is read: clamped, counted" : "an error: model.clamp is false";
    parts += fmt::format("{}ABOVE by {} {} ({})", parts.empty() ? "" : "; ", v(a.above_by), t.unit, what);
  }
  return s + parts;
}

std::string short_name(const AxisCoverage& a) { return text_of(a).label; }
}  // namespace

bool TableCoverage::any_clamped() const {
  for (const AxisCoverage* a : {&force, &speed, &bhp})
    if (a->below_clamped || a->above_clamped) return true;
  return false;
}

bool TableCoverage::any_error() const {
  for (const AxisCoverage* a : {&force, &speed, &bhp})
    if (a->below_error || a->above_error) return true;
  return false;
}

TableCoverage table_coverage(const CutterTable& table, const TableQueries& asked, const TableRangePolicy& policy) {
  TableCoverage c;
  c.table_name = table.table().source_name;
  c.cutters = asked.cutters;
  c.policy = policy;
  c.force = axis_coverage(table_axis::force, asked.force_per_width, table.force_min(), table.force_max(), false,
                          policy.clamp, true);
  if (const auto& src = table.table().scratch_source; src && !src->knot_thrust_min_N_per_m.empty()) {
    QueryRange lo, hi;
    for (double f : src->knot_thrust_min_N_per_m)
      if (std::isfinite(f)) lo.add(f);
    for (double f : src->knot_thrust_max_N_per_m)
      if (std::isfinite(f)) hi.add(f);
    if (!lo.empty()) c.shallowest_thrust = lo;
    c.below_rule = src->below_shallowest_rule;
    if (!hi.empty()) c.deepest_thrust = hi;
  }

  c.speed = axis_coverage(table_axis::speed, asked.speed, table.speed_min(), table.speed_max(), policy.low_speed_clamp,
                          policy.clamp, false);
  if (table.has_bhp_axis()) {
    c.bhp = axis_coverage(table_axis::bhp, asked.bhp, table.bhp_min(), table.bhp_max(), policy.clamp, policy.clamp,
                          false);
  } else {
    c.bhp.axis = table_axis::bhp;
    c.bhp.asked = asked.bhp;
    c.bhp.tabulated = false;
  }
  return c;
}

std::string coverage_verdict(const TableCoverage& c) {
  std::string clamped, errors;
  const auto add = [](std::string& list, const AxisCoverage& a, bool below, bool above) {
    if (below) list += fmt::format("{}{} below", list.empty() ? "" : ", ", short_name(a));
    if (above) list += fmt::format("{}{} above", list.empty() ? "" : ", ", short_name(a));
  };
  for (const AxisCoverage* a : {&c.force, &c.speed, &c.bhp}) {
    add(clamped, *a, a->below_clamped, a->above_clamped);
    add(errors, *a, a->below_error, a->above_error);
  }
  std::string s;
  if (!errors.empty()) {
    s = fmt::format("the run stops: look-ups outside the table where clamping is not allowed ({} the table)", errors);
    if (!clamped.empty()) s += fmt::format("; clamped look-ups besides: {}", clamped);
    return s;
  }
  if (!clamped.empty()) return fmt::format("clamped look-ups: yes ({} the table)", clamped);
  s = "clamped look-ups: none";
  if (c.force.below_by > 0) s += " (forces below the table read the line from the origin, which is no clamp)";
  return s;
}

std::vector<std::string> coverage_lines(const TableCoverage& c) {
  std::vector<std::string> out;
  for (const AxisCoverage* a : {&c.force, &c.speed, &c.bhp}) out.push_back(axis_line(*a, c.policy));
  if (c.shallowest_thrust.has_value() && c.deepest_thrust.has_value())
    out.push_back(fmt::format("made from scratches: below the shallowest scratch's thrust ({:.3g} .. {:.3g} MN/m over "
                              "the table's speeds and BHPs) it is extrapolated (rule '{}'), not a measurement; above "
                              "the deepest's ({:.3g} .. {:.3g} MN/m) it holds that scratch's depth, a lower bound; "
                              "forces asked {:.3g} .. {:.3g} MN/m",
                              c.shallowest_thrust->min * 1e-6, c.shallowest_thrust->max * 1e-6, c.below_rule,
                              c.deepest_thrust->min * 1e-6, c.deepest_thrust->max * 1e-6,
                              c.force.asked.empty() ? 0.0 : c.force.asked.min * 1e-6,
                              c.force.asked.empty() ? 0.0 : c.force.asked.max * 1e-6));
  out.push_back(coverage_verdict(c));
  return out;
}

std::vector<std::string> coverage_report(BitModel& model, const std::vector<QueryPlan>& plans) {
  std::vector<std::string> out;
  std::vector<TableQueries> q;
  std::vector<std::string> failed;
  for (const QueryPlan& p : plans) {
    out.push_back(fmt::format("{}: WOB {:.4g} .. {:.4g} kN, {:.4g} .. {:.4g} rpm, BHP {:.4g} .. {:.4g} MPa, {} share{}",
                              p.what, p.wob.min / 1e3, p.wob.max / 1e3, p.rpm.min, p.rpm.max, p.bhp.min / 1e6,
                              p.bhp.max / 1e6, p.settled ? "as-loaded and settled" : "as-loaded",
                              p.settled ? " (settled at the range's corners)" : ""));
    for (std::string& f : add_range_queries(model, p.wob, p.rpm, p.bhp, p.settled, q)) failed.push_back(std::move(f));
  }
  for (std::size_t t = 0; t < model.table_count(); ++t) {
    const TableCoverage c = table_coverage(model.table(t), q.size() > t ? q[t] : TableQueries{}, model.options().range);
    out.push_back(fmt::format("table {} ({} of {} cutters read it):", c.table_name.empty() ? "(in memory)" : c.table_name,
                              c.cutters, model.cutter_count()));
    for (const std::string& l : coverage_lines(c)) out.push_back("  " + l);
  }
  for (const std::string& f : failed) out.push_back("not included: " + f);
  return out;
}

}  // namespace drillsim::bit
