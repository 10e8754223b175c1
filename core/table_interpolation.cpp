#include "core/table_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/hash.hpp"

namespace drillsim {

const char* to_string(InterpolationScheme s) {
  return s == InterpolationScheme::multilinear ? "multilinear" : "monotone_cubic";
}

// ---- 1-D ------------------------------------------------------------------------------------

GridPosition locate(std::span<const double> grid, double x) {
  GridPosition p;
  const std::size_t n = grid.size();
  if (n == 1) {
    const double v = grid[0];
    const double tol = 1e-9 * std::abs(v);
    p.side = x < v - tol ? -1 : (x > v + tol ? 1 : 0);
    return p;
  }
  // Values within a hair of an edge (rounding in V = ω ρ, say) count as on it.
  const double tol = 1e-12 * (grid[n - 1] - grid[0]);
  if (x <= grid[0]) {
    p.side = x < grid[0] - tol ? -1 : 0;
    return p;
  }
  if (x >= grid[n - 1]) {
    p.side = x > grid[n - 1] + tol ? 1 : 0;
    p.lo = n - 2;
    p.t = 1.0;
    return p;
  }
  const auto it = std::upper_bound(grid.begin(), grid.end(), x);
  p.lo = static_cast<std::size_t>(it - grid.begin()) - 1;
  p.t = (x - grid[p.lo]) / (grid[p.lo + 1] - grid[p.lo]);
  return p;
}

namespace {
int sign_of(double v) { return (v > 0) - (v < 0); }

// SciPy's one-sided three-point end slope, limited so that the end interval keeps its shape.
double pchip_end_slope(double h0, double h1, double m0, double m1) {
  if (std::isnan(m0) || std::isnan(m1)) return std::numeric_limits<double>::quiet_NaN();  // a missing node
  double d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (sign_of(d) != sign_of(m0)) {
    d = 0.0;
  } else if (sign_of(m0) != sign_of(m1) && std::abs(d) > 3.0 * std::abs(m0)) {
    d = 3.0 * m0;
  }
  return d;
}
}  // namespace

double pchip_slope_at(std::span<const double> x, const double* y, std::size_t stride, std::size_t j) {
  const std::size_t n = x.size();
  if (n < 2) return 0.0;
  auto secant = [&](std::size_t k) { return (y[(k + 1) * stride] - y[k * stride]) / (x[k + 1] - x[k]); };
  if (n == 2) return secant(0);
  if (j == 0) return pchip_end_slope(x[1] - x[0], x[2] - x[1], secant(0), secant(1));
  if (j == n - 1) return pchip_end_slope(x[n - 1] - x[n - 2], x[n - 2] - x[n - 3], secant(n - 2), secant(n - 3));
  const double m0 = secant(j - 1), m1 = secant(j);
  if (std::isnan(m0) || std::isnan(m1)) return std::numeric_limits<double>::quiet_NaN();  // a missing node
  if (m0 * m1 <= 0.0) return 0.0;  // a local extremum or a flat stretch: flat here, no overshoot
  const double h0 = x[j] - x[j - 1], h1 = x[j + 1] - x[j];
  const double w1 = 2.0 * h1 + h0, w2 = h1 + 2.0 * h0;
  return (w1 + w2) / (w1 / m0 + w2 / m1);  // weighted harmonic mean (Fritsch & Butland 1984)
}

void pchip_slopes(std::span<const double> x, const double* y, std::size_t stride, double* out) {
  for (std::size_t j = 0; j < x.size(); ++j) out[j] = pchip_slope_at(x, y, stride, j);
}

HermiteBasis HermiteBasis::at(double t, double h) {
  const double t2 = t * t, t3 = t2 * t;
  return {{2.0 * t3 - 3.0 * t2 + 1.0, -2.0 * t3 + 3.0 * t2, (t3 - 2.0 * t2 + t) * h, (t3 - t2) * h}};
}

double interpolate_1d(InterpolationScheme scheme, std::span<const double> grid, const double* y, std::size_t stride,
                      const GridPosition& p) {
  const std::size_t n = grid.size();
  if (n == 1 || p.t == 0.0) return y[p.lo * stride];
  if (p.t == 1.0) return y[(p.lo + 1) * stride];
  const double y0 = y[p.lo * stride], y1 = y[(p.lo + 1) * stride];
  if (scheme == InterpolationScheme::multilinear || n == 2) return (1.0 - p.t) * y0 + p.t * y1;
  const double m0 = pchip_slope_at(grid, y, stride, p.lo);
  const double m1 = pchip_slope_at(grid, y, stride, p.lo + 1);
  const HermiteBasis b = HermiteBasis::at(p.t, grid[p.lo + 1] - grid[p.lo]);
  return b.b[0] * y0 + b.b[1] * y1 + b.b[2] * m0 + b.b[3] * m1;
}

// ---- N-D ------------------------------------------------------------------------------------

TableInterpolator::TableInterpolator(const SurrogateTable& table, InterpolationOptions options)
    : table_(&table), options_(options), pos_(table.axis_count()) {}

std::vector<double> TableInterpolator::point_from(const std::map<std::string, double>& named) const {
  const auto& axes = table_->axes();
  std::vector<double> point(axes.size());
  for (const auto& [name, v] : named) {
    if (!table_->has_axis(name)) table_->axis(name);  // throws, listing the axes the table has
  }
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const auto it = named.find(axes[a].name);
    if (it != named.end()) {
      point[a] = it->second;
    } else if (axes[a].size() == 1) {
      point[a] = axes[a].values[0];
    } else {
      throw InputError(fmt::format("{}: a query must give '{}' (the axis has {} points)",
                                   table_->source_name.empty() ? "surrogate table" : table_->source_name,
                                   axes[a].name, axes[a].size()));
    }
  }
  return point;
}

CaseValues TableInterpolator::at(const std::map<std::string, double>& named) { return at(point_from(named)); }

namespace {
double reduce_grid(InterpolationScheme scheme, const std::vector<std::span<const double>>& grids,
                   const std::vector<std::size_t>& strides, const double* field, std::span<const GridPosition> pos,
                   std::size_t axis, std::size_t offset) {
  const std::span<const double> ax = grids[axis];
  const std::size_t stride = strides[axis];
  const GridPosition& p = pos[axis];
  const bool last = axis + 1 == grids.size();
  auto value = [&](std::size_t i) {
    return last ? field[offset + i * stride] : reduce_grid(scheme, grids, strides, field, pos, axis + 1, offset + i * stride);
  };
  const std::size_t n = ax.size();
  if (n == 1 || p.t == 0.0) return value(p.lo);
  if (p.t == 1.0) return value(p.lo + 1);
  if (scheme == InterpolationScheme::multilinear || n == 2) return (1.0 - p.t) * value(p.lo) + p.t * value(p.lo + 1);
  // Cubic: the four nodes lo-1 .. lo+2 (fewer at the ends) decide the slopes at lo and lo+1.
  const std::size_t i0 = p.lo > 0 ? p.lo - 1 : 0;
  const std::size_t i1 = std::min(p.lo + 2, n - 1);
  double y[4];
  for (std::size_t i = i0; i <= i1; ++i) y[i - i0] = value(i);
  // A node inside the subspan has its neighbours there; a subspan end is the grid's own end.
  const std::span<const double> sub = ax.subspan(i0, i1 - i0 + 1);
  const double m0 = pchip_slope_at(sub, y, 1, p.lo - i0);
  const double m1 = pchip_slope_at(sub, y, 1, p.lo + 1 - i0);
  const HermiteBasis b = HermiteBasis::at(p.t, ax[p.lo + 1] - ax[p.lo]);
  return b.b[0] * y[p.lo - i0] + b.b[1] * y[p.lo + 1 - i0] + b.b[2] * m0 + b.b[3] * m1;
}
}  // namespace

double interpolate_grid(InterpolationScheme scheme, const std::vector<std::span<const double>>& grids,
                        const double* values, std::span<const GridPosition> pos) {
  std::vector<std::size_t> strides(grids.size(), 1);
  for (std::size_t a = grids.size(); a-- > 1;) strides[a - 1] = strides[a] * grids[a].size();
  return reduce_grid(scheme, grids, strides, values, pos, 0, 0);
}

double TableInterpolator::reduce(const std::vector<double>& field, std::size_t, std::size_t) const {
  std::vector<std::span<const double>> grids;
  for (const auto& a : table_->axes()) grids.emplace_back(a.values);
  return interpolate_grid(options_.scheme, grids, field.data(), pos_);
}

CaseValues TableInterpolator::at(std::span<const double> point) {
  const auto& axes = table_->axes();
  if (point.size() != axes.size()) {
    throw std::logic_error(fmt::format("surrogate table query with {} values for {} axes", point.size(), axes.size()));
  }
  ++counters_.queries;
  bool clamped = false;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    pos_[a] = locate(axes[a].values, point[a]);
    if (pos_[a].side != 0) {
      if (!options_.clamp || !std::isfinite(point[a])) {
        throw SimulationError(fmt::format(
            "{}: query {}={:g} is outside the table's axis [{:g}, {:g}] (clamping not allowed)",
            table_->source_name.empty() ? "surrogate table" : table_->source_name, axes[a].name, point[a],
            axes[a].min(), axes[a].max()));
      }
      clamped = true;
      ++counters_.clamped_by_axis[axes[a].name];
    }
  }
  if (clamped) ++counters_.clamped_queries;
  CaseValues v{reduce(table_->cut_depth(), 0, 0), reduce(table_->cut_depth_std(), 0, 0),
               reduce(table_->horizontal_force(), 0, 0), reduce(table_->horizontal_force_std(), 0, 0)};
  if (std::isnan(v.cut_depth_m) || std::isnan(v.horizontal_force_N_per_m)) {
    if (options_.missing == MissingCasePolicy::refuse) refuse_missing(point);
    return flagged(point);
  }
  return v;
}

namespace {
// Every grid node whose value the query used, for messages: per axis the interval's ends (with
// the cubic scheme's extra neighbours), leaving out an end whose weight is exactly zero.
std::vector<std::vector<std::size_t>> stencil_nodes(const SurrogateTable& t, const std::vector<GridPosition>& pos,
                                                    InterpolationScheme scheme) {
  std::vector<std::vector<std::size_t>> nodes(t.axis_count());
  for (std::size_t a = 0; a < t.axis_count(); ++a) {
    const std::size_t n = t.axes()[a].size();
    const auto& p = pos[a];
    if (n == 1 || p.t == 0.0) {
      nodes[a] = {p.lo};
    } else if (p.t == 1.0) {
      nodes[a] = {p.lo + 1};
    } else if (scheme == InterpolationScheme::multilinear || n == 2) {
      nodes[a] = {p.lo, p.lo + 1};
    } else {
      for (std::size_t i = p.lo > 0 ? p.lo - 1 : 0; i <= std::min(p.lo + 2, n - 1); ++i) nodes[a].push_back(i);
    }
  }
  return nodes;
}

template <typename F>
void for_each_node(const std::vector<std::vector<std::size_t>>& nodes, F&& fn) {
  std::vector<std::size_t> idx(nodes.size(), 0), g(nodes.size());
  while (true) {
    for (std::size_t a = 0; a < nodes.size(); ++a) g[a] = nodes[a][idx[a]];
    fn(g);
    std::size_t a = nodes.size();
    while (a > 0) {
      --a;
      if (++idx[a] < nodes[a].size()) break;
      idx[a] = 0;
      if (a == 0) return;
    }
    if (nodes.empty()) return;
  }
}
}  // namespace

void TableInterpolator::refuse_missing(std::span<const double> point) const {
  std::string query;
  for (std::size_t a = 0; a < point.size(); ++a) query += fmt::format("{}{}={:g}", a ? ", " : "", table_->axes()[a].name, point[a]);
  std::string which;
  std::size_t count = 0;
  for_each_node(stencil_nodes(*table_, pos_, options_.scheme), [&](const std::vector<std::size_t>& g) {
    const std::size_t flat = table_->flat_index(g);
    if (!table_->is_missing(flat)) return;
    if (count++ == 0) {
      const auto& c = table_->case_info(flat);
      which = fmt::format("case {} ({}), {}{}", flat, table_->describe_point(flat), to_string(c.status),
                          c.failure_reason.empty() ? "" : ": " + c.failure_reason);
    }
  });
  throw SimulationError(fmt::format("{}: query ({}) touches {} missing case(s), first {}; rerun the sweep for it "
                                    "or allow flagged queries",
                                    table_->source_name.empty() ? "surrogate table" : table_->source_name, query,
                                    count, which));
}

CaseValues TableInterpolator::flagged(std::span<const double> point) {
  // Multilinear weights over the present corners of the query's cell, renormalised.
  std::vector<std::vector<std::size_t>> corners = stencil_nodes(*table_, pos_, InterpolationScheme::multilinear);
  double wsum = 0.0;
  CaseValues v{0, 0, 0, 0};
  for_each_node(corners, [&](const std::vector<std::size_t>& g) {
    double w = 1.0;
    for (std::size_t a = 0; a < g.size(); ++a) {
      const auto& p = pos_[a];
      if (table_->axes()[a].size() > 1) w *= g[a] == p.lo ? 1.0 - p.t : p.t;
    }
    const std::size_t flat = table_->flat_index(g);
    if (w == 0.0 || table_->is_missing(flat)) return;
    const CaseValues c = table_->values(flat);
    wsum += w;
    v.cut_depth_m += w * c.cut_depth_m;
    v.cut_depth_std_m += w * c.cut_depth_std_m;
    v.horizontal_force_N_per_m += w * c.horizontal_force_N_per_m;
    v.horizontal_force_std_N_per_m += w * c.horizontal_force_std_N_per_m;
  });
  if (wsum <= 0.0) refuse_missing(point);
  ++counters_.flagged_queries;
  v.cut_depth_m /= wsum;
  v.cut_depth_std_m /= wsum;
  v.horizontal_force_N_per_m /= wsum;
  v.horizontal_force_std_N_per_m /= wsum;
  return v;
}

SurrogateTable pin_axes(const SurrogateTable& table, const std::map<std::string, double>& pinned,
                        InterpolationOptions options) {
  std::vector<TableAxis> kept;
  std::string note;
  for (const auto& [name, v] : pinned) {
    table.axis(name);  // throws when absent
    if (name == table_axis::force || name == table_axis::speed) {
      throw InputError(fmt::format("{}: the '{}' axis cannot be pinned", table.source_name, name));
    }
    note += fmt::format("{}{}={:g}", note.empty() ? "" : ", ", name, v);
  }
  for (const auto& a : table.axes()) {
    if (!pinned.count(a.name)) kept.push_back(a);
  }
  for (const auto& [name, v] : pinned) {
    const auto& ax = table.axis(name);
    if (!options.clamp && locate(ax.values, v).side != 0) {
      throw SimulationError(fmt::format("{}: pinning {}={:g}, outside the table's axis [{:g}, {:g}]", table.source_name,
                                        name, v, ax.min(), ax.max()));
    }
  }
  SurrogateTable out(kept);
  TableInterpolator interp(table, options);
  std::vector<double> full(table.axis_count());
  for (std::size_t flat = 0; flat < out.case_count(); ++flat) {
    const auto g = out.grid_index(flat);
    std::size_t k = 0;
    for (std::size_t a = 0; a < table.axis_count(); ++a) {
      const auto& ax = table.axes()[a];
      const auto it = pinned.find(ax.name);
      full[a] = it != pinned.end() ? it->second : ax.values[g[k++]];
    }
    try {
      out.set_case(flat, interp.at(full), TableCase{});
    } catch (const SimulationError& e) {  // ranges were checked above: this is a missing case
      TableCase c;
      c.failure_reason = std::string("pinned from a missing case: ") + e.what();
      out.set_failed(flat, c);
    }
  }
  out.recipe = table.recipe + fmt::format("\n# pinned: {} ({})\n", note, to_string(options.scheme));
  out.recipe_hash = recipe_hash(out.recipe);
  out.drillsim_version = table.drillsim_version;
  out.git_revision = table.git_revision;
  out.created_at = table.created_at;
  out.source_name = table.source_name + " [" + note + "]";
  return out;
}

}  // namespace drillsim
