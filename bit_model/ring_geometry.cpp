#include "bit_model/ring_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/error.hpp"

namespace drillsim::bit {

std::size_t RingGeometry::uncovered_rings() const {
  return static_cast<std::size_t>(std::count(cover.begin(), cover.end(), RingCover::uncovered));
}
std::size_t RingGeometry::edge_only_rings() const {
  return static_cast<std::size_t>(std::count(cover.begin(), cover.end(), RingCover::edge_only));
}

namespace {
void add_sweep(RingGeometry& g, Sweep s) {
  const double a = s.centre_radius - 0.5 * s.width, b = s.centre_radius + 0.5 * s.width;
  const double dr = g.ring_width;
  const std::size_t K = g.ring_count;
  const auto first = static_cast<std::size_t>(std::clamp(std::floor(a / dr), 0.0, static_cast<double>(K - 1)));
  const auto last = static_cast<std::size_t>(std::clamp(std::ceil(b / dr) - 1.0, 0.0, static_cast<double>(K - 1)));
  s.first_ring = first;
  for (std::size_t k = first; k <= last; ++k) {
    const double lo = k * dr, hi = (k + 1) * dr;
    s.overlap.push_back(std::max(0.0, std::min(b, hi) - std::max(a, lo)));
  }
  // Trim overlaps at the ends that are only rounding (an annulus ending on a ring boundary).
  const double hair = 1e-9 * dr;
  while (!s.overlap.empty() && s.overlap.back() <= hair) s.overlap.pop_back();
  std::size_t lead = 0;
  while (lead < s.overlap.size() && s.overlap[lead] <= hair) ++lead;
  s.overlap.erase(s.overlap.begin(), s.overlap.begin() + static_cast<std::ptrdiff_t>(lead));
  s.first_ring += lead;
  g.sweeps.push_back(std::move(s));
}
}  // namespace

RingGeometry build_ring_geometry(const BitLayout& layout, std::size_t K) {
  if (K < 1) throw InputError("bit model: the ring count must be >= 1");
  RingGeometry g;
  g.bit_radius = layout.bit_radius;
  g.ring_count = K;
  g.ring_width = layout.bit_radius / static_cast<double>(K);
  g.mid_radius.resize(K);
  g.area.resize(K);
  for (std::size_t k = 0; k < K; ++k) {
    g.mid_radius[k] = (static_cast<double>(k) + 0.5) * g.ring_width;
    g.area[k] = 2.0 * std::numbers::pi * g.mid_radius[k] * g.ring_width;
  }
  for (std::size_t i = 0; i < layout.cutters.size(); ++i) {
    const CutterDef& c = layout.cutters[i];
    const double w = c.swept_width();
    if (c.radius - 0.5 * w < 0.0) {
      // Crosses the axis: two half-cutters, each [0, w/2], on opposite sides, half the force each.
      g.split_cutters.push_back(i);
      for (int half = 0; half < 2; ++half) {
        add_sweep(g, Sweep{i, 0.5, 0.5 * w, 0.25 * w, c.angle + half * std::numbers::pi, c.side_rake, 0, {}});
      }
    } else {
      add_sweep(g, Sweep{i, 1.0, w, c.radius, c.angle, c.side_rake, 0, {}});
    }
  }
  // Passes and the union coverage of each ring.
  g.passes.assign(K, 0);
  std::vector<std::vector<std::pair<double, double>>> pieces(K);
  for (const Sweep& s : g.sweeps) {
    const double a = std::max(0.0, s.centre_radius - 0.5 * s.width), b = s.centre_radius + 0.5 * s.width;
    for (std::size_t j = 0; j < s.overlap.size(); ++j) {
      const std::size_t k = s.first_ring + j;
      ++g.passes[k];
      pieces[k].emplace_back(std::max(a, k * g.ring_width), std::min(b, (k + 1) * g.ring_width));
    }
  }
  g.coverage.assign(K, 0.0);
  g.cover.assign(K, RingCover::uncovered);
  for (std::size_t k = 0; k < K; ++k) {
    auto& p = pieces[k];
    std::sort(p.begin(), p.end());
    double covered = 0.0, end = -1.0;
    for (const auto& [lo, hi] : p) {
      const double start = std::max(lo, end);
      if (hi > start) covered += hi - start;
      end = std::max(end, hi);
    }
    g.coverage[k] = std::min(1.0, covered / g.ring_width);
    if (g.coverage[k] >= 1.0 - 1e-9) {
      g.cover[k] = RingCover::covered;
    } else if (g.coverage[k] > 1e-12) {
      g.cover[k] = RingCover::edge_only;
    }
  }
  return g;
}

}  // namespace drillsim::bit
