#include "bit_model/bit_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim::bit {

double OperatingPoint::omega() const { return 2.0 * std::numbers::pi * rpm / 60.0; }

BitModel::BitModel(BitLayout layout, std::vector<TableSpec> tables, BitModelOptions options)
    : layout_(std::move(layout)), options_(options) {
  layout_.name_cutters();
  layout_.validate(fmt::format("bit layout '{}'", layout_.name));
  if (tables.empty()) throw InputError("bit model: no surrogate table given");
  if (options_.rings < 1) throw InputError("bit model: rings must be >= 1");
  geometry_ = build_ring_geometry(layout_, options_.rings);
  for (auto& t : tables) tables_.emplace_back(std::move(t.table), t.back_rake, options_.scheme, options_.range);

  // Each cutter reads the table made for its back rake (the nearest within tolerance), else the
  // table that states none.
  cutter_table_.resize(layout_.cutters.size());
  for (std::size_t i = 0; i < layout_.cutters.size(); ++i) {
    const CutterDef& c = layout_.cutters[i];
    std::optional<std::size_t> best, generic;
    double best_gap = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < tables_.size(); ++t) {
      const auto& br = tables_[t].back_rake();
      if (!br) {
        if (!generic) generic = t;
        continue;
      }
      const double gap = std::abs(*br - c.back_rake);
      if (gap <= options_.back_rake_tolerance && gap < best_gap) {
        best_gap = gap;
        best = t;
      }
    }
    if (!best) best = generic;
    if (!best) {
      std::string have;
      for (const auto& t : tables_) have += fmt::format("{}{:.3g}°", have.empty() ? "" : ", ", *t.back_rake() * 180 / std::numbers::pi);
      throw InputError(fmt::format("bit layout '{}': cutter {} ('{}') has back rake {:.3g}° and no table is made for it "
                                   "(tables for: {})",
                                   layout_.name, i + 1, c.name, c.back_rake * 180 / std::numbers::pi, have));
    }
    cutter_table_[i] = *best;
  }
  ring_members_.assign(geometry_.ring_count, {});
  for (std::size_t e = 0; e < geometry_.sweeps.size(); ++e) {
    const Sweep& s = geometry_.sweeps[e];
    for (std::size_t j = 0; j < s.overlap.size(); ++j) {
      ring_members_[s.first_ring + j].emplace_back(static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(j));
    }
  }
}

double BitModel::face_area() const { return std::numbers::pi * layout_.bit_radius * layout_.bit_radius; }

double BitModel::overload_force_per_width() const {
  if (options_.overload_force_per_width > 0) return options_.overload_force_per_width;
  double top = std::numeric_limits<double>::infinity();
  for (const auto& t : tables_) top = std::min(top, t.force_max());
  return top;
}

std::vector<double> BitModel::as_loaded_forces(double wob) const {
  const std::size_t M = layout_.cutters.size();
  std::vector<double> F(M, wob / static_cast<double>(M));
  if (options_.load_share == LoadShare::swept_width) {
    double total = 0.0;
    for (const auto& c : layout_.cutters) total += c.swept_width();
    for (std::size_t i = 0; i < M; ++i) F[i] = wob * layout_.cutters[i].swept_width() / total;
  }
  return F;
}

void BitModel::prepare_tables(const OperatingPoint& op) {
  if (!(std::isfinite(op.wob) && std::isfinite(op.rpm) && std::isfinite(op.bhp))) {
    throw SimulationError(fmt::format("bit model: operating point not finite (WOB {:g} N, {:g} rpm, BHP {:g} Pa)", op.wob,
                                      op.rpm, op.bhp));
  }
  for (auto& t : tables_) {
    t.set_bhp(op.bhp);
    t.set_speed(op.omega(), geometry_.mid_radius);
  }
}

namespace {
inline double basis_value(const ForceBasis& b, const double* y, const double* m) {
  double v = b.c[0] * y[b.j0] + b.c[1] * y[b.j1];
  if (b.cubic) v += b.c[2] * m[b.j0] + b.c[3] * m[b.j1];
  return v;
}
inline double basis_slope(const ForceBasis& b, const double* y, const double* m) {
  double v = b.dc[0] * y[b.j0] + b.dc[1] * y[b.j1];
  if (b.cubic) v += b.dc[2] * m[b.j0] + b.dc[3] * m[b.j1];
  return v;
}
}  // namespace

void BitModel::evaluate(const OperatingPoint& op, std::span<const double> forces, BitState& s) {
  const std::size_t M = layout_.cutters.size(), K = geometry_.ring_count;
  if (forces.size() != M) throw std::logic_error("bit model: one force per cutter expected");
  s.counts = {};
  prepare_tables(op);
  s.cutter_force.assign(forces.begin(), forces.end());
  s.cutter_tangential.assign(M, 0.0);
  s.cutter_max_depth.assign(M, 0.0);
  s.cutter_mean_depth.assign(M, 0.0);
  s.sweep_tangential.assign(geometry_.sweeps.size(), 0.0);
  s.ring_depth_per_rev.assign(K, 0.0);
  s.ring_rop.assign(K, 0.0);
  std::vector<double> overlap_sum(M, 0.0);
  s.cutter_off_table_queries.assign(M, 0);
  s.cutter_below_threshold.assign(M, 0);
  std::vector<std::size_t> below_threshold_sweeps(M, 0), sweeps_of(M, 0);
  for (const Sweep& sw : geometry_.sweeps) sweeps_of[sw.cutter] += sw.overlap.empty() ? 0 : 1;
  double tob = 0.0;
  const double* rho = geometry_.mid_radius.data();
  for (std::size_t e = 0; e < geometry_.sweeps.size(); ++e) {
    const Sweep& sw = geometry_.sweeps[e];
    const std::size_t n = sw.overlap.size();
    if (n == 0) continue;
    const CutterTable& tab = tables_[cutter_table_[sw.cutter]];
    const std::size_t first = sw.first_ring, last = first + n - 1;
    const std::size_t number = sw.cutter + 1;
    const std::string& cname = layout_.cutters[sw.cutter].name;
    if (tab.forbidden_rings(first, last) > 0) {
      for (std::size_t k = first; k <= last; ++k) {
        if (tab.forbidden_rings(k, k)) {
          const double v = std::abs(op.omega()) * rho[k];
          const bool low = v < tab.speed_min();
          throw SimulationError(fmt::format(
              "bit model: cutter {} ('{}') reads the table outside its speed axis ({}): it sweeps ring r = {:.4g} mm "
              "at V = {:.4g} m/s, outside the table's speeds [{:.4g}, {:.4g}] m/s ({} them; {})",
              number, cname, table_axis::speed, rho[k] * 1e3, v, tab.speed_min(), tab.speed_max(),
              low ? "below" : "above",
              low ? "model.low_speed: clamp uses the lowest tabulated speed, counted and warned"
                  : "clamping not allowed: model.clamp: true uses the nearest tabulated speed, counted and warned"));
        }
      }
    }
    if (tab.bhp_clamped() && !tab.clamp_allowed()) {
      throw SimulationError(fmt::format(
          "bit model: cutter {} ('{}') reads the table outside its BHP axis ({}): BHP {:.4g} Pa is {} the table's "
          "range [{:.4g}, {:.4g}] Pa (clamping not allowed: model.clamp: true uses the edge value, counted and warned)",
          number, cname, table_axis::bhp, op.bhp, tab.bhp_side() < 0 ? "below" : "above", tab.bhp_min(),
          tab.bhp_max()));
    }
    const std::size_t low_rings = tab.low_speed_rings(first, last), high_rings = tab.high_speed_rings(first, last);
    s.counts.low_speed_queries += low_rings;
    s.counts.clamped_speed_queries += high_rings;
    if (tab.bhp_clamped()) {
      s.counts.clamped_bhp_queries += n;
      (tab.bhp_side() < 0 ? s.counts.clamped_bhp_low_queries : s.counts.clamped_bhp_high_queries) += n;
    }
    const double f = sw.share * forces[sw.cutter] / sw.width;
    ForceBasis b;
    try {
      b = tab.force_basis(f, n, s.counts);
    } catch (const SimulationError& err) {
      throw SimulationError(fmt::format("bit model: cutter {} ('{}') at WOB {:.4g} N: {}", number, cname, op.wob,
                                        err.what()));
    }
    // Which of this sweep's look-ups left the table (any axis): all of them when the force or the
    // BHP did, else the rings whose speed did.
    const bool all_off = b.side != 0 || tab.bhp_clamped();
    const bool some_off = all_off || low_rings + high_rings > 0;
    const std::size_t off = all_off ? n : low_rings + high_rings;
    s.counts.off_table_queries += off;
    s.cutter_off_table_queries[sw.cutter] += off;
    double off_torque = 0.0, sweep_torque = 0.0;
    double H = 0.0, dmax = 0.0, dsum = 0.0, osum = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = first + j;
      const double O = sw.overlap[j];
      // A table depth below zero (the cutter rides on the grains above the reference surface: no
      // cut) removes no rock: the ring takes zero, never a negative depth.
      const double d = std::max(0.0, basis_value(b, tab.depth_row(k), b.cubic ? tab.depth_slope_row(k) : nullptr));
      const double h = basis_value(b, tab.horizontal_row(k), b.cubic ? tab.horizontal_slope_row(k) : nullptr);
      s.ring_depth_per_rev[k] += d * O;
      H += h * O;
      tob += h * O * rho[k];
      sweep_torque += h * O * rho[k];
      if (some_off && (all_off || tab.low_speed_rings(k, k) + tab.high_speed_rings(k, k) > 0)) off_torque += h * O * rho[k];
      dmax = std::max(dmax, d);
      dsum += d * O;
      osum += O;
    }
    if (!std::isfinite(H) || !std::isfinite(dsum)) explain_missing(op, e, forces);
    s.counts.off_table_power += std::abs(op.omega()) * off_torque;
    if (f < tab.scratch_floor()) s.counts.below_scratch_power += std::abs(op.omega()) * sweep_torque;
    if (tab.scratch_ceiling() > 0 && f > tab.scratch_ceiling())
      s.counts.above_scratch_power += std::abs(op.omega()) * sweep_torque;
    if (dsum <= 0.0 && f > 0.0) below_threshold_sweeps[sw.cutter] += 1;
    s.sweep_tangential[e] = H;
    s.cutter_tangential[sw.cutter] += H;
    s.cutter_max_depth[sw.cutter] = std::max(s.cutter_max_depth[sw.cutter], dmax);
    s.cutter_mean_depth[sw.cutter] += dsum;
    overlap_sum[sw.cutter] += osum;
  }
  for (std::size_t i = 0; i < M; ++i) {
    if (overlap_sum[i] > 0) s.cutter_mean_depth[i] /= overlap_sum[i];
    s.cutter_below_threshold[i] = sweeps_of[i] > 0 && below_threshold_sweeps[i] == sweeps_of[i] ? 1 : 0;
  }
  const double revs_per_s = op.rpm / 60.0;
  double mrr = 0.0;  // m³/s
  for (std::size_t k = 0; k < K; ++k) {
    s.ring_depth_per_rev[k] /= geometry_.ring_width;
    s.ring_rop[k] = revs_per_s * s.ring_depth_per_rev[k];
    mrr += s.ring_rop[k] * geometry_.area[k];
  }
  const double A = face_area();
  s.rop = mrr / A;
  s.tob = tob;
  s.power = op.omega() * tob;
  s.counts.power += std::abs(s.power);
  s.mse_rotary = s.rop > 0 ? s.power / (A * s.rop) : std::numeric_limits<double>::infinity();
  s.mse_teale = op.wob / A + s.mse_rotary;
}

double BitModel::cut_threshold(const OperatingPoint& op) {
  prepare_tables(op);
  double best = std::numeric_limits<double>::infinity();
  for (const Sweep& sw : geometry_.sweeps) {
    if (sw.overlap.empty()) continue;
    const CutterTable& tab = tables_[cutter_table_[sw.cutter]];
    best = std::min(best, tab.cut_threshold(sw.first_ring, sw.first_ring + sw.overlap.size() - 1));
  }
  return best;
}

BitState BitModel::evaluate(const OperatingPoint& op, std::span<const double> forces) {
  BitState s;
  evaluate(op, forces, s);
  return s;
}

void BitModel::depth_per_rev(const OperatingPoint& op, std::span<const double> forces, std::vector<double>& q,
                             std::vector<std::vector<double>>* jac) {
  TableQueryCounts counts;  // trial points of the solver are not counted
  prepare_tables(op);
  const std::size_t K = geometry_.ring_count;
  q.assign(K, 0.0);
  if (jac) jac->resize(geometry_.sweeps.size());
  for (std::size_t e = 0; e < geometry_.sweeps.size(); ++e) {
    const Sweep& sw = geometry_.sweeps[e];
    const std::size_t n = sw.overlap.size();
    const CutterTable& tab = tables_[cutter_table_[sw.cutter]];
    const double f = sw.share * forces[sw.cutter] / sw.width;
    const ForceBasis b = tab.force_basis(f, n, counts, true);
    const double df_dF = sw.share / sw.width;
    if (jac) (*jac)[e].resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = sw.first_ring + j;
      const double* y = tab.depth_row(k);
      const double* m = b.cubic ? tab.depth_slope_row(k) : nullptr;
      const double d = basis_value(b, y, m);
      q[k] += std::max(0.0, d) * sw.overlap[j];  // no negative depth (as in evaluate)
      if (jac) (*jac)[e][j] = d > 0.0 ? basis_slope(b, y, m) * df_dF * sw.overlap[j] / geometry_.ring_width : 0.0;
    }
  }
  for (auto& v : q) v /= geometry_.ring_width;
}

void BitModel::explain_missing(const OperatingPoint& op, std::size_t e, std::span<const double> forces) const {
  const Sweep& sw = geometry_.sweeps[e];
  const CutterTable& tab = tables_[cutter_table_[sw.cutter]];
  InterpolationOptions o;
  o.scheme = options_.scheme;
  o.clamp = true;  // ranges were handled; this is about missing cases
  TableInterpolator probe(tab.table(), o);
  const double f = std::min(sw.share * forces[sw.cutter] / sw.width, tab.force_max());
  for (std::size_t j = 0; j < sw.overlap.size(); ++j) {
    const std::size_t k = sw.first_ring + j;
    std::map<std::string, double> q{{table_axis::force, std::max(f, tab.force_min())}, {table_axis::speed, tab.ring_speed(k)}};
    if (tab.has_bhp_axis()) q[table_axis::bhp] = op.bhp;
    try {
      probe.at(q);
    } catch (const SimulationError& err) {
      throw SimulationError(fmt::format("bit model: cutter '{}' at ring r = {:.4g} mm: {}", layout_.cutters[sw.cutter].name,
                                        geometry_.mid_radius[k] * 1e3, err.what()));
    }
  }
  throw SimulationError(fmt::format("bit model: cutter '{}' gave a value that is not finite (table {})",
                                    layout_.cutters[sw.cutter].name, tab.table().source_name));
}

}  // namespace drillsim::bit
