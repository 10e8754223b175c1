#include "bit_model/cutter_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim::bit {

void TableQueryCounts::add(const TableQueryCounts& o) {
  queries += o.queries;
  low_speed_queries += o.low_speed_queries;
  clamped_speed_queries += o.clamped_speed_queries;
  clamped_force_queries += o.clamped_force_queries;
  below_table_force_queries += o.below_table_force_queries;
  clamped_bhp_queries += o.clamped_bhp_queries;
  clamped_bhp_low_queries += o.clamped_bhp_low_queries;
  clamped_bhp_high_queries += o.clamped_bhp_high_queries;
  off_table_queries += o.off_table_queries;
  power += o.power;
  off_table_power += o.off_table_power;
  below_scratch_queries += o.below_scratch_queries;
  below_scratch_power += o.below_scratch_power;
  above_scratch_queries += o.above_scratch_queries;
  above_scratch_power += o.above_scratch_power;
}

CutterTable::CutterTable(SurrogateTable table, std::optional<double> back_rake, InterpolationScheme scheme,
                         TableRangePolicy policy)
    : table_(std::move(table)), back_rake_(back_rake), scheme_(scheme), policy_(policy) {
  const std::string name = table_.source_name.empty() ? "surrogate table" : table_.source_name;
  for (const auto& a : table_.axes()) {
    if (a.name != table_axis::force && a.name != table_axis::speed && a.name != table_axis::bhp) {
      throw InputError(fmt::format("{}: axis '{}' must be pinned to a value for the bit model (it is quasi-static)",
                                   name, a.name));
    }
  }
  fa_ = *table_.axis_index(table_axis::force);
  va_ = *table_.axis_index(table_axis::speed);
  pa_ = table_.axis_index(table_axis::bhp);
  F_ = table_.axes()[fa_].values;
  V_ = table_.axes()[va_].values;
  nF_ = F_.size();
  nV_ = V_.size();
  if (F_.front() < 0) throw InputError(fmt::format("{}: the force axis starts below 0", name));
  SD_.assign(nF_ * nV_, 0.0);
  SH_ = SMD_ = SMH_ = SD_;
}

void CutterTable::set_bhp(double P) {
  if (have_bhp_ && P == bhp_) return;
  bhp_side_ = 0;
  GridPosition pp;
  if (pa_) {
    const auto& Pax = table_.axes()[*pa_].values;
    pp = locate(Pax, P);
    bhp_side_ = pp.side;  // the edge is used; the bit model refuses it unless clamping is allowed
  }
  const std::size_t sf = table_.stride(fa_), sv = table_.stride(va_);
  for (std::size_t j = 0; j < nF_; ++j) {
    for (std::size_t l = 0; l < nV_; ++l) {
      const std::size_t base = j * sf + l * sv;
      if (pa_) {
        const auto& Pax = table_.axes()[*pa_].values;
        const std::size_t sp = table_.stride(*pa_);
        SD_[j * nV_ + l] = interpolate_1d(scheme_, Pax, &table_.cut_depth()[base], sp, pp);
        SH_[j * nV_ + l] = interpolate_1d(scheme_, Pax, &table_.horizontal_force()[base], sp, pp);
      } else {
        SD_[j * nV_ + l] = table_.cut_depth()[base];
        SH_[j * nV_ + l] = table_.horizontal_force()[base];
      }
    }
    if (scheme_ == InterpolationScheme::monotone_cubic) {
      pchip_slopes(V_, &SD_[j * nV_], 1, &SMD_[j * nV_]);
      pchip_slopes(V_, &SH_[j * nV_], 1, &SMH_[j * nV_]);
    }
  }
  const auto& src = table_.scratch_source;
  const bool knots = src && fa_ == 0 && !src->knot_thrust_min_N_per_m.empty();
  scratch_floor_ = knots ? scratch_knot_thrust_at(P, false) : 0.0;
  scratch_ceiling_ = knots ? scratch_knot_thrust_at(P, true) : 0.0;
  bhp_ = P;
  have_bhp_ = true;
  omega_ = -1.0;  // ring slices are stale
}

void CutterTable::set_speed(double omega, const std::vector<double>& rho) {
  if (omega == omega_ && Vk_.size() == rho.size()) return;
  const std::size_t K = rho.size();
  D_.assign(K * nF_, 0.0);
  H_.assign(K * nF_, 0.0);
  const bool cubic = scheme_ == InterpolationScheme::monotone_cubic;
  if (cubic) {
    MD_.assign(K * nF_, 0.0);
    MH_.assign(K * nF_, 0.0);
  }
  Vk_.assign(K, 0.0);
  low_.assign(K + 1, 0);
  high_.assign(K + 1, 0);
  bad_.assign(K + 1, 0);
  const std::span<const double> Vg(V_);
  for (std::size_t k = 0; k < K; ++k) {
    const double v = std::abs(omega) * rho[k];
    GridPosition p = locate(Vg, v);
    int low = 0, high = 0, bad = 0;
    if (p.side < 0) {
      low = 1;
      bad = policy_.low_speed_clamp ? 0 : 1;
    } else if (p.side > 0) {
      high = 1;
      bad = policy_.clamp ? 0 : 1;
    }
    Vk_[k] = p.side < 0 ? V_.front() : (p.side > 0 ? V_.back() : v);
    low_[k + 1] = low_[k] + low;
    high_[k + 1] = high_[k] + high;
    bad_[k + 1] = bad_[k] + bad;
    double* d = &D_[k * nF_];
    double* h = &H_[k * nF_];
    for (std::size_t j = 0; j < nF_; ++j) {
      const double* sd = &SD_[j * nV_];
      const double* sh = &SH_[j * nV_];
      if (nV_ == 1 || p.t == 0.0) {
        d[j] = sd[p.lo];
        h[j] = sh[p.lo];
      } else if (p.t == 1.0) {
        d[j] = sd[p.lo + 1];
        h[j] = sh[p.lo + 1];
      } else if (!cubic || nV_ == 2) {
        d[j] = (1.0 - p.t) * sd[p.lo] + p.t * sd[p.lo + 1];
        h[j] = (1.0 - p.t) * sh[p.lo] + p.t * sh[p.lo + 1];
      } else {
        const HermiteBasis b = HermiteBasis::at(p.t, V_[p.lo + 1] - V_[p.lo]);
        const double* md = &SMD_[j * nV_];
        const double* mh = &SMH_[j * nV_];
        d[j] = b.b[0] * sd[p.lo] + b.b[1] * sd[p.lo + 1] + b.b[2] * md[p.lo] + b.b[3] * md[p.lo + 1];
        h[j] = b.b[0] * sh[p.lo] + b.b[1] * sh[p.lo + 1] + b.b[2] * mh[p.lo] + b.b[3] * mh[p.lo + 1];
      }
    }
    if (cubic) {
      pchip_slopes(F_, d, 1, &MD_[k * nF_]);
      pchip_slopes(F_, h, 1, &MH_[k * nF_]);
    }
  }
  omega_ = omega;
}

double CutterTable::bhp_min() const { return pa_ ? table_.axes()[*pa_].values.front() : bhp_; }
double CutterTable::bhp_max() const { return pa_ ? table_.axes()[*pa_].values.back() : bhp_; }

double CutterTable::cut_threshold(std::size_t first, std::size_t last) const {
  // Per ring: the force above which the table cuts at every tabulated force (a DEM table need not
  // be monotone at its smallest forces, where the cutter rides on the grains): from the last node
  // that does not cut, linear to the next one. The lowest over the rings.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = first; k <= last && k < Vk_.size(); ++k) {
    const double* d = depth_row(k);
    std::size_t j = nF_;
    while (j > 0 && d[j - 1] > 0) --j;  // d[j..] > 0
    if (j == 0) return 0.0;             // every node cuts, and so the line from the origin
    if (j == nF_) continue;             // the top force does not cut on this ring
    const std::size_t i = j - 1;        // the last node that does not cut
    best = std::min(best, F_[i] + (F_[j] - F_[i]) * (-d[i]) / (d[j] - d[i]));
  }
  return best;
}

double CutterTable::scratch_knot_thrust_at(double P, bool deepest) const {
  const auto& src = table_.scratch_source;
  const std::vector<double>& per_column = deepest ? src->knot_thrust_max_N_per_m : src->knot_thrust_min_N_per_m;
  // The columns are the table's points at force index 0 (force is the first axis of such a table).
  const std::size_t nP = pa_ ? table_.axes()[*pa_].size() : 1;
  GridPosition pp;
  if (pa_) pp = locate(table_.axes()[*pa_].values, P);
  double out = deepest ? std::numeric_limits<double>::infinity() : 0.0;
  for (std::size_t l = 0; l < nV_; ++l) {
    std::vector<std::size_t> g(table_.axis_count(), 0);
    g[va_] = l;
    double f = 0.0;
    if (pa_) {
      g[*pa_] = pp.lo;
      const double lo = per_column[table_.flat_index(g)];
      g[*pa_] = std::min(pp.lo + 1, nP - 1);
      const double hi = per_column[table_.flat_index(g)];
      f = pp.side < 0 ? lo : pp.side > 0 ? hi : lo + pp.t * (hi - lo);  // the edge outside the axis
    } else {
      f = per_column[table_.flat_index(g)];
    }
    if (!std::isfinite(f)) continue;  // a column without knots (every scratch failed)
    out = deepest ? std::min(out, f) : std::max(out, f);
  }
  return std::isfinite(out) ? out : 0.0;
}

ForceBasis CutterTable::force_basis(double f, std::size_t lookups, TableQueryCounts& counts, bool silent_clamp) const {
  ForceBasis b;
  counts.queries += lookups;
  if (f < scratch_floor_) counts.below_scratch_queries += lookups;
  if (scratch_ceiling_ > 0 && f > scratch_ceiling_) counts.above_scratch_queries += lookups;
  const double F0 = F_.front();
  if (f < F0) {
    // Below the table: the straight line from the origin (zero force, zero cut and drag).
    b.side = -1;
    b.c[0] = F0 > 0 ? f / F0 : 1.0;
    b.dc[0] = F0 > 0 ? 1.0 / F0 : 0.0;
    counts.below_table_force_queries += lookups;
    return b;
  }
  const GridPosition p = locate(F_, f);
  if (p.side > 0) {
    if (!policy_.clamp && !silent_clamp) {
      throw SimulationError(fmt::format(
          "{}: force per unit width {:.4g} N/m is above the table's range [{:.4g}, {:.4g}] N/m on the force axis "
          "({}) (clamping not allowed: lower the WOB, use a table that reaches further, or give model.clamp: true "
          "to use the edge value, counted and warned)",
          table_.source_name.empty() ? "surrogate table" : table_.source_name, f, F_.front(), F_.back(),
          table_axis::force));
    }
    b.side = 1;
    b.j0 = b.j1 = static_cast<std::uint32_t>(nF_ - 1);
    b.c[0] = 1.0;
    if (!silent_clamp) counts.clamped_force_queries += lookups;
    return b;
  }
  b.j0 = static_cast<std::uint32_t>(p.lo);
  if (nF_ == 1) {
    b.c[0] = 1.0;
    return b;
  }
  const double h = F_[p.lo + 1] - F_[p.lo];
  b.j1 = b.j0 + 1;
  if (p.t == 0.0 || p.t == 1.0 || scheme_ == InterpolationScheme::multilinear || nF_ == 2) {
    // Linear in the interval (also exactly on a node, where the derivative is the interval's slope:
    // the settled-share solver needs one, and a missing neighbour is then rightly "touched").
    b.c[0] = 1.0 - p.t;
    b.c[1] = p.t;
    b.dc[0] = -1.0 / h;
    b.dc[1] = 1.0 / h;
    return b;
  }
  const HermiteBasis hb = HermiteBasis::at(p.t, h);
  const double t = p.t, t2 = t * t;
  b.cubic = true;
  for (int i = 0; i < 4; ++i) b.c[i] = hb.b[i];
  b.dc[0] = (6.0 * t2 - 6.0 * t) / h;
  b.dc[1] = (-6.0 * t2 + 6.0 * t) / h;
  b.dc[2] = 3.0 * t2 - 4.0 * t + 1.0;
  b.dc[3] = 3.0 * t2 - 2.0 * t;
  return b;
}

}  // namespace drillsim::bit
