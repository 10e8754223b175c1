#include "app/info_printers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "bit_model/bit_notes.hpp"
#include "core/scratch_table.hpp"
#include "core/surrogate_table.hpp"
#include "core/table_consistency.hpp"
#include "cutter_dem/code_version.hpp"
#include "cutter_dem/sweep/seed_rule.hpp"

namespace drillsim::app {
namespace {

struct Spread {
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
  double mean_rel_std = 0;  // mean of std / value over the present cases
  std::size_t n = 0;
};

Spread spread_of(const SurrogateTable& t, const std::vector<double>& v, const std::vector<double>& s) {
  Spread out;
  double rel = 0;
  std::size_t nrel = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (t.is_missing(i)) continue;
    ++out.n;
    out.min = std::min(out.min, v[i]);
    out.max = std::max(out.max, v[i]);
    if (std::abs(v[i]) > 0 && std::isfinite(s[i])) {
      rel += s[i] / std::abs(v[i]);
      ++nrel;
    }
  }
  out.mean_rel_std = nrel ? rel / nrel : 0.0;
  return out;
}

// A table made from scratches (decision 102): what it was inverted from, column by column.
void print_scratch_source(const SurrogateTable& t) {
  const ScratchSource& src = *t.scratch_source;
  const std::size_t nd = src.depth_m.size();
  const std::size_t columns = nd ? src.thrust_N_per_m.size() / nd : 0;
  std::printf("made from %zu scratches (depth control) per column, inverted at the force axis (monotone "
              "regression, linear, rule '%s' below the shallowest; docs/surrogate_table.md):\n", nd,
              src.below_shallowest_rule.c_str());
  for (std::size_t c = 0; c < columns; ++c) {
    // The column's values on the axes after force (row-major over them).
    std::string where;
    std::size_t rest = c;
    for (std::size_t a = t.axis_count(); a-- > 1;) {
      const TableAxis& ax = t.axes()[a];
      where = fmt::format("{}={:g}", ax.name, ax.values[rest % ax.size()]) + (where.empty() ? "" : ", ") + where;
      rest /= ax.size();
    }
    std::string row;
    for (std::size_t i = 0; i < nd; ++i) {
      const std::size_t p = i * columns + c;
      row += fmt::format("{}{:g} mm: {:.4g}/{:.4g}", i ? "; " : "", src.depth_m[i] * 1e3, src.thrust_N_per_m[p] * 1e-3,
                         src.horizontal_force_N_per_m[p] * 1e-3);
    }
    const long pooled = c < src.pooled.size() ? static_cast<long>(src.pooled[c]) : 0;
    std::printf("  %s: d: thrust/F_h kN/m  %s%s\n", where.c_str(), row.c_str(),
                pooled ? fmt::format(" ({} scratches pooled)", pooled).c_str() : "");
  }
  // The scratches' depths in grains: a scratch's forces depend on d/R_min and level off only from
  // kResolvedDepthInGrains (decision 123), so a reader sees which of the table's depths are resolved.
  if (const std::optional<double> r = bit::table_grain_radius(t); r && nd > 0) {
    std::string xs;
    std::size_t below = 0;
    for (std::size_t i = 0; i < nd; ++i) {
      xs += fmt::format("{}{:.3g}", i ? ", " : "", src.depth_m[i] / *r);
      below += src.depth_m[i] < kResolvedDepthInGrains * *r;
    }
    std::printf("  depths in grains d/R_min (R_min %g mm): %s; %zu of %zu below the %g radii from which a scratch's "
                "forces stop changing with the grain size (decision 123)\n",
                *r * 1e3, xs.c_str(), below, nd, kResolvedDepthInGrains);
  }
}

void print_surrogate_table(const h5::Reader& reader) {
  const SurrogateTable t = SurrogateTable::read(reader.path());
  std::printf("%s: surrogate table (format %s)\n", reader.path().string().c_str(),
              reader.has_attribute("/", "format_version") ? fmt::format("{:g}", reader.attribute_double("/", "format_version")).c_str() : "?");
  std::printf("  made by drillsim %s (%s) at %s, recipe hash %s\n", t.drillsim_version.c_str(), t.git_revision.c_str(),
              t.created_at.c_str(), t.recipe_hash.c_str());
  const std::string_view here = dem::cut_code_version();
  std::printf("  DEM code version %s (this build: %s%s)\n",
              t.code_version.empty() ? "not recorded (made before versions were recorded)" : t.code_version.c_str(),
              std::string(here).c_str(),
              t.code_version == here              ? ", the same"
              : t.made_or_reproduced_by(here)     ? ", which re-ran some of its cases with the same bits"
                                                  : ", differs");
  if (!t.reproduced_by.empty()) {
    std::string list;
    for (const std::string& v : t.reproduced_by) list += (list.empty() ? "" : ", ") + v;
    std::printf("  reproduced by DEM code versions %s (bench/tables/check_reproduction.py)\n", list.c_str());
  }
  std::printf("axes (fields are [%s]):\n", [&] {
    std::string s;
    for (const auto& a : t.axes()) s += (s.empty() ? "" : " x ") + std::to_string(a.size());
    return s;
  }().c_str());
  for (const auto& a : t.axes()) {
    std::string pts;
    for (std::size_t i = 0; i < a.size() && i < 8; ++i) pts += fmt::format("{}{:g}", i ? ", " : "", a.values[i]);
    if (a.size() > 8) pts += fmt::format(", ... ({} more)", a.size() - 8);
    std::printf("  %-20s %3zu point(s) in [%g, %g]: %s\n", a.name.c_str(), a.size(), a.min(), a.max(), pts.c_str());
  }
  if (t.scratch_source) print_scratch_source(t);
  const std::size_t failed = t.cases_failed(), missing = t.cases_missing();
  double wall = 0;
  for (std::size_t i = 0; i < t.case_count(); ++i) wall += t.case_info(i).wall_seconds;
  std::printf("cases: %zu, done %zu, failed %zu, pending %zu; total case time %.4g s\n", t.case_count(),
              t.case_count() - missing, failed, missing - failed, wall);
  std::printf("%s\n", table_seeds_line(t).c_str());
  std::size_t noted = 0, first_noted = t.case_count();
  for (std::size_t i = 0; i < t.case_count(); ++i)
    if (!t.is_missing(i) && !t.case_info(i).note.empty() && noted++ == 0) first_noted = i;
  if (noted > 0)
    std::printf("  %zu done case(s) carry a note; the first, case %zu (%s): %s\n", noted, first_noted,
                t.describe_point(first_noted).c_str(), t.case_info(first_noted).note.c_str());
  std::size_t shown = 0;
  for (std::size_t i = 0; i < t.case_count() && shown < 20; ++i) {
    if (!t.is_missing(i)) continue;
    const auto& c = t.case_info(i);
    std::printf("  missing case %zu (%s): %s%s\n", i, t.describe_point(i).c_str(), to_string(c.status),
                c.failure_reason.empty() ? "" : (": " + c.failure_reason).c_str());
    ++shown;
  }
  if (missing > shown) std::printf("  ... and %zu more missing cases\n", missing - shown);
  const Spread d = spread_of(t, t.cut_depth(), t.cut_depth_std());
  const Spread h = spread_of(t, t.horizontal_force(), t.horizontal_force_std());
  if (d.n > 0) {
    std::printf("values over %zu present cases:\n", d.n);
    std::printf("  mean cut depth            %.4g .. %.4g mm, spread (std / mean) %.2g%% on average\n", d.min * 1e3,
                d.max * 1e3, 100 * d.mean_rel_std);
    std::printf("  mean horizontal force     %.4g .. %.4g kN/m, spread %.2g%% on average\n", h.min * 1e-3, h.max * 1e-3,
                100 * h.mean_rel_std);
  }
  const ConsistencyReport rep = check_table_consistency(t);
  if (rep.ok()) {
    std::printf("consistency: ok (%zu neighbour pairs checked: depth does not fall as force rises nor rise as BHP "
                "rises beyond the standard error)\n",
                rep.pairs_checked);
  } else {
    std::printf("consistency: %zu violation(s) in %zu neighbour pairs beyond the standard error:\n",
                rep.violations.size(), rep.pairs_checked);
    std::size_t n = 0;
    for (const auto& v : rep.violations) {
      if (n++ == 20) {
        std::printf("  ...\n");
        break;
      }
      std::printf("  %s: case %zu (%s) -> case %zu: depth changes by %.3g mm, standard error %.3g mm\n", v.law.c_str(),
                  v.from_case, t.describe_point(v.from_case).c_str(), v.to_case, v.change_m * 1e3,
                  v.standard_error_m * 1e3);
    }
  }
  std::printf("recipe:\n");
  std::size_t start = 0;
  while (start < t.recipe.size()) {
    const std::size_t nl = t.recipe.find('\n', start);
    const std::string line = t.recipe.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    std::printf("  | %s\n", line.c_str());
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
}

}  // namespace

std::string table_seeds_line(const SurrogateTable& t) {
  // A fixed list, or adaptive seeds (then what ended each point, as /cases/seed_stop records it).
  std::size_t fewest = 0, most = 0, adaptive = 0, met = 0, at_max = 0;
  for (std::size_t i = 0; i < t.case_count(); ++i) {
    if (t.is_missing(i)) continue;
    const TableCase& c = t.case_info(i);
    fewest = fewest == 0 ? c.seeds.size() : std::min(fewest, c.seeds.size());
    most = std::max(most, c.seeds.size());
    if (c.seed_stop.empty()) continue;
    ++adaptive;
    met += c.seed_stop == dem::seed_stop_name(dem::SeedStop::tolerance_met);
    at_max += c.seed_stop == dem::seed_stop_name(dem::SeedStop::maximum_reached);
  }
  if (adaptive == 0) return fmt::format("seeds: {} to {} per point (a fixed list)", fewest, most);
  return fmt::format("seeds: {} to {} per point (adaptive): tolerance met at {} point(s), maximum reached at {}, other {}",
                     fewest, most, met, at_max, adaptive - met - at_max);
}

bool print_specialised_info(const h5::Reader& reader) {
  if (!reader.has_attribute("/", "kind")) return false;
  const std::string kind = reader.attribute_string("/", "kind");
  if (kind == surrogate_table_kind) {
    print_surrogate_table(reader);
    return true;
  }
  return false;
}

}  // namespace drillsim::app
