#include "bit_model/bit_notes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "core/scratch_table.hpp"

namespace drillsim::bit {

std::optional<double> table_grain_radius(const SurrogateTable& table) {
  // The recipe's material line holds "... rmin <R_min in m> ratio ..." (cutter_dem's recipe text).
  std::istringstream in(table.recipe);
  std::string word;
  while (in >> word) {
    if (word == "rmin") {
      double r = 0;
      if (in >> r && r > 0 && std::isfinite(r)) return r;
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::string ratio_text(double num, double den, const std::string& format, const std::string& why_na) {
  if (!std::isfinite(num) || !std::isfinite(den) || den == 0.0) return "n/a (" + why_na + ")";
  return fmt::format(fmt::runtime(format), num / den);
}

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// "1–12, 15, 17–18" for cutter numbers (from 1).
std::string cutter_list(const std::vector<std::size_t>& numbers) {
  std::string out;
  for (std::size_t i = 0; i < numbers.size();) {
    std::size_t j = i;
    while (j + 1 < numbers.size() && numbers[j + 1] == numbers[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") +
           (j == i ? fmt::format("{}", numbers[i]) : fmt::format("{}–{}", numbers[i], numbers[j]));
    i = j + 1;
  }
  return out;
}

std::string mn_per_m(double f) { return fmt::format("{:.3g} MN/m", f / 1e6); }
}  // namespace

BitNotes notes_for_point(BitModel& model, const OperatingPoint& op, const BitState& state,
                         const TableQueryCounts& c, const PointFigures& fig, const RockStrength& rock,
                         Summary& summary) {
  BitNotes notes;
  const std::size_t M = model.cutter_count();
  const CutterTable& t0 = model.table(0);

  // ---- every look-up outside the table, by axis and side, and the work it carries ---------------
  summary.set("table_clamped_queries", c.off_table_queries);
  summary.set("table_clamped_queries_force_low", c.below_table_force_queries);
  summary.set("table_clamped_queries_force_high", c.clamped_force_queries);
  summary.set("table_clamped_queries_speed_low", c.low_speed_queries);
  summary.set("table_clamped_queries_speed_high", c.clamped_speed_queries);
  summary.set("table_clamped_queries_bhp_low", c.clamped_bhp_low_queries);
  summary.set("table_clamped_queries_bhp_high", c.clamped_bhp_high_queries);
  summary.set("table_clamped_work_fraction", std::min(1.0, c.off_table_work_fraction()));  // rounding
  std::vector<std::size_t> off_cutters;
  for (std::size_t i = 0; i < state.cutter_off_table_queries.size(); ++i)
    if (state.cutter_off_table_queries[i] > 0) off_cutters.push_back(i + 1);
  summary.set("table_clamped_cutters", off_cutters.size());
  if (c.off_table_queries > 0) {
    std::vector<std::string> parts;
    auto part = [&](std::size_t n, const std::string& what) {
      if (n > 0) parts.push_back(fmt::format("{} {}", n, what));
    };
    part(c.below_table_force_queries,
         fmt::format("with the force below {} (the line from the origin)", mn_per_m(t0.force_min())));
    part(c.clamped_force_queries, fmt::format("with the force above {} (clamped)", mn_per_m(t0.force_max())));
    part(c.low_speed_queries, fmt::format("with the speed below {:.3g} m/s (that speed used)", t0.speed_min()));
    part(c.clamped_speed_queries, fmt::format("with the speed above {:.3g} m/s (clamped)", t0.speed_max()));
    part(c.clamped_bhp_low_queries, fmt::format("with the BHP below {:.3g} MPa (clamped)", t0.bhp_min() / 1e6));
    part(c.clamped_bhp_high_queries, fmt::format("with the BHP above {:.3g} MPa (clamped)", t0.bhp_max() / 1e6));
    std::string list;
    for (std::size_t i = 0; i < parts.size(); ++i) list += (i ? ", " : "") + parts[i];
    notes.warnings.push_back(fmt::format(
        "table range: {} of {} look-ups {} are outside the table ({}); {:.1f}% of the bit's work (torque × speed) "
        "comes from them; at the nominal point {} of {} cutters read off the table{}",
        c.off_table_queries, c.queries, fig.counts_scope, list, 100.0 * c.off_table_work_fraction(),
        off_cutters.size(), M, off_cutters.empty() ? "" : " (" + cutter_list(off_cutters) + ")"));
  }

  // ---- a table made from scratches: what its extrapolated ends carry ---------------------------
  if (t0.table().scratch_source) {
    // Each end: its summary keys and, when it was read, a warning of its share of the work.
    auto end_of_scratches = [&](const char* key, std::size_t n, double fraction, const std::string& where) {
      summary.set(fmt::format("table_{}_queries", key), n);
      summary.set(fmt::format("table_{}_work_fraction", key), std::min(1.0, fraction));
      if (n > 0)
        notes.warnings.push_back(fmt::format("table made from scratches: {} of {} look-ups {} have a force per width {}; "
                                             "{:.1f}% of the bit's work comes from them",
                                             n, c.queries, fig.counts_scope, where, 100.0 * fraction));
    };
    end_of_scratches("below_shallowest_scratch", c.below_scratch_queries, c.below_scratch_work_fraction(),
                     fmt::format("below the shallowest scratch's thrust ({} at this BHP), where the table is "
                                 "extrapolated below its scratches (rule '{}'), an assumption and not a scratch",
                                 mn_per_m(t0.scratch_floor()), t0.table().scratch_source->below_shallowest_rule));
    end_of_scratches("above_deepest_scratch", c.above_scratch_queries, c.above_scratch_work_fraction(),
                     fmt::format("above the deepest scratch's thrust ({} at this BHP), where the table holds that "
                                 "scratch's depth and F_h: a lower bound on the depth (the cutter would cut deeper)",
                                 mn_per_m(t0.scratch_ceiling())));
  }

  // ---- the cut threshold ---------------------------------------------------------------------
  const double threshold = model.cut_threshold(op);
  summary.set("table_cut_threshold_N_per_m", threshold);
  std::vector<std::size_t> below;
  for (std::size_t i = 0; i < state.cutter_below_threshold.size(); ++i)
    if (state.cutter_below_threshold[i]) below.push_back(i + 1);
  summary.set("cutters_below_cut_threshold", below.size());
  double width = 0;
  for (const auto& cd : model.layout().cutters) width += cd.swept_width();
  const double f_mean = width > 0 ? fig.wob / width : 0.0;  // N/m, the mean force per unit width
  const bool on_bottom = fig.wob > 0 && fig.rpm > 0;
  const bool no_cut = on_bottom && !(fig.rop > no_drilling_rop);
  summary.set("below_cut_threshold", no_cut);
  const std::string thr_text = std::isfinite(threshold)
                                   ? fmt::format("the table's cut threshold ({} per cutter)", mn_per_m(threshold))
                                   : std::string("the table's cut threshold (no tabulated force cuts at this speed and BHP)");
  if (no_cut) {
    notes.lines.push_back(fmt::format("ROP: none — the cutters' force per width ({} on average) is below {}; MSE "
                                      "n/a (no rock removed)",
                                      mn_per_m(f_mean), thr_text));
    notes.warnings.push_back(fmt::format("no cut: at WOB {:.4g} kN the cutters' force per width ({} on average) is "
                                         "below {}: the bit removes no rock (ROP 0, MSE n/a)",
                                         fig.wob / 1e3, mn_per_m(f_mean), thr_text));
  } else if (!below.empty()) {
    notes.warnings.push_back(fmt::format("{} of {} cutters ({}) are below {} and remove no rock", below.size(), M,
                                         cutter_list(below), thr_text));
  }

  // ---- plausibility --------------------------------------------------------------------------
  const double D = 2.0 * model.layout().bit_radius;
  const bool drills = on_bottom && fig.rop > no_drilling_rop && std::isfinite(fig.mse);
  const std::string why_no_mse = on_bottom ? "no rock removed" : "off bottom or not turning";
  double ccs = nan;
  if (rock.ucs) {
    const double sp = std::sin(rock.friction_angle);
    ccs = *rock.ucs + fig.bhp * (1 + sp) / (1 - sp);
  }
  summary.set("rock_ucs_Pa", rock.ucs ? *rock.ucs : nan);
  summary.set("rock_confined_strength_Pa", ccs);
  summary.set("mse_over_ucs", drills && rock.ucs ? fig.mse / *rock.ucs : nan);
  summary.set("mse_over_confined_strength", drills ? fig.mse / ccs : nan);
  const std::string teale =
      "Teale 1965: MSE ≈ CCS at ~100% efficiency; field bits run at 30–40% (as usually quoted): MSE ≈ 2.5–3.5 × CCS";
  if (!rock.ucs) {
    notes.lines.push_back("MSE / UCS: n/a (no rock.ucs given)");
  } else if (!drills) {
    notes.lines.push_back(fmt::format("MSE / UCS: n/a ({})", why_no_mse));
  } else {
    const double r = fig.mse / ccs;
    const std::string verdict =
        r < 0.8   ? "below the rock's strength: implausible for a real bit (the table removes rock for less energy "
                    "than crushing it takes)"
        : r < 2.5 ? "more efficient than field bits usually are"
        : r <= 3.5 ? "as field bits usually run"
                   : "inefficient (a dull, balling or floundering bit, or a table whose cutter does not cut cleanly)";
    notes.lines.push_back(fmt::format("MSE / UCS: {:.2f} (UCS {:.4g} MPa)", fig.mse / *rock.ucs, *rock.ucs / 1e6));
    notes.lines.push_back(fmt::format("MSE / confined strength: {:.2f} (CCS {:.4g} MPa = UCS + BHP (1+sin φ)/(1−sin φ), "
                                      "BHP {:.4g} MPa, φ {:.0f}°) — {}; {}",
                                      r, ccs / 1e6, fig.bhp / 1e6, rock.friction_angle * 180 / std::numbers::pi,
                                      verdict, teale));
  }
  const double mu = on_bottom ? 3.0 * fig.tob / (fig.wob * D) : nan;
  summary.set("bit_friction_coefficient", mu);
  {
    std::string verdict;
    if (std::isfinite(mu)) verdict = mu < 0.2 ? " — below" : (mu <= 0.6 ? " — within" : " — above");
    notes.lines.push_back(fmt::format(
        "bit friction coefficient μ = 3·TOB/(WOB·D): {}{} the range 0.2–0.6 quoted for PDC bits (Pessier & Fear "
        "1992, as usually quoted)",
        ratio_text(3.0 * fig.tob, fig.wob * D, "{:.2f}", "no WOB"), verdict));
  }
  const double per_rev = fig.rpm > 0 ? fig.rop / (fig.rpm / 60.0) : nan;
  summary.set("depth_of_cut_per_rev_m", per_rev);
  // Per pass: the mean over the cutters that cut of each one's mean depth over its rings.
  double pass_sum = 0;
  std::size_t cutting = 0;
  for (double d : state.cutter_mean_depth) {
    if (d > 0) {
      pass_sum += d;
      ++cutting;
    }
  }
  const double per_pass = cutting > 0 ? pass_sum / static_cast<double>(cutting) : nan;
  summary.set("depth_of_cut_per_pass_m", per_pass);
  const std::optional<double> grain = table_grain_radius(t0.table());
  summary.set("table_grain_radius_m", grain ? *grain : nan);
  summary.set("depth_per_pass_over_grain_radius", grain && std::isfinite(per_pass) ? per_pass / *grain : nan);
  notes.lines.push_back(fmt::format(
      "depth of cut: {} per revolution, {} per cutter pass{}", std::isfinite(per_rev) ? fmt::format("{:.3g} mm", per_rev * 1e3) : "n/a (not turning)",
      std::isfinite(per_pass) ? fmt::format("{:.3g} mm", per_pass * 1e3) : "n/a (no cutter cuts)",
      grain ? (std::isfinite(per_pass) ? fmt::format(" = {:.2f} × the table's smallest grain radius ({:.3g} mm)",
                                                     per_pass / *grain, *grain * 1e3)
                                       : fmt::format(" (the table's smallest grain radius: {:.3g} mm)", *grain * 1e3))
            : " (the table does not state its grain size)"));
  summary.set("depth_per_pass_resolved_over_grain_radius", kResolvedDepthInGrains);
  if (grain && std::isfinite(per_pass) && per_pass < *grain) {
    notes.warnings.push_back(fmt::format(
        "resolution: the mean depth per cutter pass ({:.3g} mm) is below the DEM's resolution (its smallest grain "
        "radius, {:.3g} mm): the table's depths there are the grain tops' noise rather than a resolved cut",
        per_pass * 1e3, *grain * 1e3));
  } else if (grain && std::isfinite(per_pass) && per_pass < kResolvedDepthInGrains * *grain) {
    notes.warnings.push_back(fmt::format(
        "grain size: the mean depth per cutter pass ({:.3g} mm) is {:.2g} × the table's smallest grain radius; a "
        "scratch's forces stop changing with the grain size only from about {:g} grain radii deep ({:.3g} mm here; "
        "docs/cutting.md, \"Depth of cut and grain size are one variable\"): shallower, they carry a grain-scale "
        "excess (1.5–2.3× at 2–4 radii on the default recipe at 30 MPa), so this ROP and MSE are the grain size's as "
        "much as the rock's",
        per_pass * 1e3, per_pass / *grain, kResolvedDepthInGrains, kResolvedDepthInGrains * *grain * 1e3));
  }
  for (const auto& w : notes.warnings) summary.warn(w);
  return notes;
}

}  // namespace drillsim::bit
