#include "app/coupling/table_comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "app/coupling/layout_comparison.hpp"
#include "bit_model/bit_notes.hpp"

namespace drillsim::app {
namespace ds = drillstring;

BitModelBitSpec compared_table_spec(const BitModelBitSpec& spec, const bit::ComparedTable& c) {
  BitModelBitSpec v = spec;
  v.tables = {c.ref};
  v.table_plan.reset();
  v.table_scene_file.clear();
  v.compare_tables.clear();
  v.compare_layouts.clear();
  return v;
}

double vard_gain(const ds::DrillFigures& with_tool, const std::optional<ds::DrillFigures>& without) {
  if (!without || !(without->mean_rop > bit::no_drilling_rop)) return std::nan("");
  return with_tool.mean_rop / without->mean_rop;
}

namespace {
void widen(TableRange& r, double v) {
  r.low = std::min(r.low, v);
  r.high = std::max(r.high, v);
}
// A run that does not drill has no MSE: infinite, so it opens the range's high end.
double mse_or_inf(const ds::DrillFigures& f) {
  return f.mean_rop > bit::no_drilling_rop && std::isfinite(f.mse) ? f.mse : std::numeric_limits<double>::infinity();
}
}  // namespace

TableComparison compare_tables(const BitModelBitSpec& spec, const ds::DrillSetup& setup, const bit::OperatingPoint& op,
                               const ds::DrillFigures& own, const std::optional<ds::DrillFigures>& own_without) {
  const auto t0 = std::chrono::steady_clock::now();
  TableComparison out;
  out.rop = {own.mean_rop, own.mean_rop};
  out.mse = {mse_or_inf(own), mse_or_inf(own)};
  if (own_without) out.rop_without = TableRange{own_without->mean_rop, own_without->mean_rop};
  const double g0 = vard_gain(own, own_without);
  if (std::isfinite(g0)) out.gain = TableRange{g0, g0};
  bool above = std::isfinite(g0) && g0 > 1.0, below = std::isfinite(g0) && g0 < 1.0;
  for (const bit::ComparedTable& c : spec.compare_tables) {
    const LayoutFigures l = drill_layout(compared_table_spec(spec, c), setup, op, own_without.has_value(), false);
    out.tables.push_back({c.label, c.ref.file.string(), l.with_tool, l.without_tool});
    widen(out.rop, l.with_tool.mean_rop);
    widen(out.mse, mse_or_inf(l.with_tool));
    if (out.rop_without && l.without_tool) widen(*out.rop_without, l.without_tool->mean_rop);
    const double g = vard_gain(l.with_tool, l.without_tool);
    if (std::isfinite(g)) {
      if (out.gain) widen(*out.gain, g);
      else out.gain = TableRange{g, g};
      above = above || g > 1.0;
      below = below || g < 1.0;
    }
  }
  out.gain_changes_side = above && below;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::optional<std::string> table_comparison_warning(const TableComparison& c) {
  if (!c.gain_changes_side) return std::nullopt;
  std::string labels;
  for (const auto& t : c.tables) labels += (labels.empty() ? "" : ", ") + t.label;
  return fmt::format("VARD gain: x{:.3f} to x{:.3f} across this table and the compared ones ({}): the tool helps on "
                     "some and hinders on others, so whether it helps here is the tables' modelling choice, not a "
                     "figure of the rock",
                     c.gain->low, c.gain->high, labels);
}

void summarise_table_comparison(Summary& s, const TableComparison& c) {
  s.set("compared_tables", c.tables.size());
  for (std::size_t k = 0; k < c.tables.size(); ++k) {
    const ComparedTableFigures& t = c.tables[k];
    const std::string p = fmt::format("compared_table_{}_", k + 1);
    s.set(p + "label", t.label);
    s.set(p + "file", t.file);
    s.set(p + "mean_rop_m_per_h", t.with_tool.mean_rop * 3600.0);
    s.set(p + "tob_mean_N_m", t.with_tool.tob_mean);
    s.set(p + "mse_Pa", std::isfinite(mse_or_inf(t.with_tool)) ? t.with_tool.mse : std::nan(""));
    if (t.without_tool) {
      s.set(p + "without_vard_mean_rop_m_per_h", t.without_tool->mean_rop * 3600.0);
      s.set(p + "vard_rop_gain", vard_gain(t.with_tool, t.without_tool));
    }
  }
  const auto finite_or_nan = [](double v) { return std::isfinite(v) ? v : std::nan(""); };
  s.set("mean_rop_m_per_h_tables_low", c.rop.low * 3600.0);
  s.set("mean_rop_m_per_h_tables_high", c.rop.high * 3600.0);
  s.set("mse_Pa_tables_low", finite_or_nan(c.mse.low));
  s.set("mse_Pa_tables_high", finite_or_nan(c.mse.high));
  if (c.rop_without) {
    s.set("without_vard_mean_rop_m_per_h_tables_low", c.rop_without->low * 3600.0);
    s.set("without_vard_mean_rop_m_per_h_tables_high", c.rop_without->high * 3600.0);
  }
  if (c.gain) {
    s.set("vard_rop_gain_tables_low", c.gain->low);
    s.set("vard_rop_gain_tables_high", c.gain->high);
  }
  s.set("vard_rop_gain_changes_side_across_tables", c.gain_changes_side);
  s.set("compare_tables_seconds", c.seconds);
  if (const auto w = table_comparison_warning(c)) s.warn(*w);
}

std::string table_comparison_text(const TableComparison& c, const ds::DrillFigures& own,
                                  const std::optional<ds::DrillFigures>& own_without) {
  const auto mse_text = [](const ds::DrillFigures& f) {
    const double m = mse_or_inf(f);
    return std::isfinite(m) ? fmt::format("{:.0f}", m / 1e6) : std::string("n/a");
  };
  const auto gain_text = [](double g) { return std::isfinite(g) ? fmt::format("x{:.3f}", g) : std::string("n/a"); };
  const bool plain = own_without.has_value();
  std::string out = "the same run on tables made under other stated choices (bit.compare_tables; ROP in m/h):\n";
  out += fmt::format("  {:<28}{:>12}{}{:>10}{}\n", "table", plain ? "with VARD" : "ROP",
                     plain ? fmt::format("{:>15}", "without VARD") : "", "MSE MPa",
                     plain ? fmt::format("{:>11}", "VARD gain") : "");
  const auto line = [&](const std::string& label, const ds::DrillFigures& a, const std::optional<ds::DrillFigures>& b) {
    out += fmt::format("  {:<28}{:>12.2f}{}{:>10}{}\n", label, a.mean_rop * 3600,
                       plain && b ? fmt::format("{:>15.2f}", b->mean_rop * 3600) : (plain ? fmt::format("{:>15}", "n/a") : ""),
                       mse_text(a), plain ? fmt::format("{:>11}", gain_text(vard_gain(a, b))) : "");
  };
  line("this scene's table", own, own_without);
  for (const auto& t : c.tables) line(t.label, t.with_tool, t.without_tool);
  out += fmt::format("  range: ROP {:.2f}-{:.2f} m/h", c.rop.low * 3600, c.rop.high * 3600);
  if (c.gain) out += fmt::format(", VARD gain x{:.3f}-x{:.3f}", c.gain->low, c.gain->high);
  out += c.gain_changes_side ? " — the gain changes side: whether the tool helps is the tables' choice, not the rock's\n"
                             : "\n";
  return out;
}

}  // namespace drillsim::app
