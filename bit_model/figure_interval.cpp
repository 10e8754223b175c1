#include "bit_model/figure_interval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/scratch_table.hpp"

namespace drillsim::bit {

SurrogateTable shifted_table(const SurrogateTable& table, double k_depth, double k_force) {
  SurrogateTable out = table;
  for (std::size_t i = 0; i < out.case_count(); ++i) {
    if (out.is_missing(i)) continue;
    CaseValues v = out.values(i);
    v.cut_depth_m += k_depth * v.cut_depth_std_m;
    v.horizontal_force_N_per_m += k_force * v.horizontal_force_std_N_per_m;
    out.set_case(i, v, out.case_info(i));
  }
  out.recipe_hash = fmt::format("{}{:+g}depth{:+g}force_spread", table.recipe_hash, k_depth, k_force);
  return out;
}

std::vector<TableSpec> shifted_tables(std::vector<TableSpec> tables, double k_depth, double k_force) {
  for (auto& t : tables) t.table = shifted_table(t.table, k_depth, k_force);
  return tables;
}

std::array<SpreadCorner, 2> spread_corners(double k) { return {SpreadCorner{-k, +k}, SpreadCorner{+k, -k}}; }

std::optional<std::vector<TableSpec>> other_scratch_rule_tables(const std::vector<TableSpec>& tables) {
  bool any = false;
  std::vector<TableSpec> out = tables;
  for (TableSpec& t : out) {
    if (!t.table.scratch_source) continue;
    const auto rule = below_shallowest_from(t.table.scratch_source->below_shallowest_rule);
    const BelowShallowest other =
        rule == BelowShallowest::origin ? BelowShallowest::extend : BelowShallowest::origin;
    t.table = with_below_shallowest_rule(t.table, other);
    any = true;
  }
  if (!any) return std::nullopt;
  return out;
}

InterpolationScheme other_scheme(InterpolationScheme s) {
  return s == InterpolationScheme::multilinear ? InterpolationScheme::monotone_cubic : InterpolationScheme::multilinear;
}

FigureInterval figure_interval(double central, std::span<const double> corners, std::optional<double> other,
                               IntervalKind kind) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  FigureInterval iv;
  iv.central = central;
  bool bad = std::isnan(central) || !std::isfinite(central);
  double lo = central, hi = central;
  for (double c : corners) {
    if (std::isnan(c)) bad = true;
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  if (other) {
    if (std::isnan(*other)) bad = true;
    iv.interpolation_error = std::abs(*other - central);  // infinite when the other scheme removes no rock
  }
  if (bad) {  // no figure, or an evaluation without one: the interval is n/a
    iv.low = iv.high = iv.spread_low = iv.spread_high = nan;
    return iv;
  }
  iv.spread_low = lo;
  iv.spread_high = hi;
  if (kind == IntervalKind::derived) {  // a ratio: the envelope of every evaluation
    iv.low = other ? std::min(lo, *other) : lo;
    iv.high = other ? std::max(hi, *other) : hi;
    return iv;
  }
  // Every figure carried (ROP, TOB, MSE, the VARD gain) is non-negative: the interpolation error does
  // not take the low end below zero.
  iv.low = lo >= 0 ? std::max(0.0, lo - iv.interpolation_error) : lo - iv.interpolation_error;
  iv.high = hi + iv.interpolation_error;
  return iv;
}

std::string interval_text(const FigureInterval& iv, double scale, const char* value_fmt, const char* unit) {
  const auto num = [&](double v) {
    return std::isfinite(v) ? fmt::format(fmt::runtime(value_fmt), v / scale) : std::string("n/a");
  };
  return fmt::format("{} {} [{}, {}]", num(iv.central), unit, num(iv.low), num(iv.high));
}

PointIntervals point_intervals(const BitLayout& layout, const std::vector<TableSpec>& tables,
                               const BitModelOptions& options, const PointReport& central, bool settled,
                               const IntervalOptions& interval) {
  const auto evaluate = [&](std::vector<TableSpec> t, InterpolationScheme scheme) {
    BitModelOptions o = options;
    o.scheme = scheme;
    BitModel m(layout, std::move(t), o);
    return analyse_operating_point(m, central.op, settled);
  };
  std::vector<PointReport> corners;
  for (const SpreadCorner& c : spread_corners(interval.spread_k)) {
    corners.push_back(evaluate(shifted_tables(tables, c.k_depth, c.k_force), options.scheme));
  }
  // A table made from scratches: the other rule below its scratches is one more corner.
  if (const auto rule_tables = other_scratch_rule_tables(tables)) corners.push_back(evaluate(*rule_tables, options.scheme));
  std::optional<PointReport> other;
  if (interval.interpolation) other = evaluate(tables, other_scheme(options.scheme));
  const auto make = [&](auto get, IntervalKind kind = IntervalKind::primary) {
    std::vector<double> v;
    for (const auto& c : corners) v.push_back(get(c));
    return figure_interval(get(central), v, other ? std::optional<double>(get(*other)) : std::nullopt, kind);
  };
  constexpr IntervalKind ratio = IntervalKind::derived;
  PointIntervals out;
  out.evaluations = corners.size() + (other ? 1 : 0);
  out.rop = make([](const PointReport& r) { return r.loaded.rop; });
  out.tob = make([](const PointReport& r) { return r.loaded.tob; });
  out.mse_rotary = make([](const PointReport& r) { return r.loaded.mse_rotary; }, ratio);
  out.mse_teale = make([](const PointReport& r) { return r.loaded.mse_teale; }, ratio);
  if (settled && central.has_settled) {
    out.settled_rop = make([](const PointReport& r) { return r.settled.rop; });
    out.settled_tob = make([](const PointReport& r) { return r.settled.tob; });
    out.settled_mse_teale = make([](const PointReport& r) { return r.settled.mse_teale; }, ratio);
  }
  return out;
}

}  // namespace drillsim::bit
