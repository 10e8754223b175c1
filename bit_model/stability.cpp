#include "bit_model/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace drillsim::bit {

StabilityReport assess_stability(const BitModel& model, const BitState& s, double wob) {
  StabilityReport r;
  const RingGeometry& g = model.rings();
  r.uncovered_rings = g.uncovered_rings();
  r.edge_only_rings = g.edge_only_rings();
  double sa = 0, s1 = 0, lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (std::size_t k = 0; k < g.ring_count; ++k) {
    if (!(g.coverage[k] > 0)) continue;
    ++r.cut_rings;
    sa += g.area[k];
    s1 += g.area[k] * s.ring_rop[k];
    lo = std::min(lo, s.ring_rop[k]);
    hi = std::max(hi, s.ring_rop[k]);
  }
  if (sa > 0) {
    r.ring_rop_mean = s1 / sa;
    double var = 0;
    for (std::size_t k = 0; k < g.ring_count; ++k) {
      if (g.coverage[k] > 0) var += g.area[k] * (s.ring_rop[k] - r.ring_rop_mean) * (s.ring_rop[k] - r.ring_rop_mean);
    }
    var /= sa;
    r.ring_rop_cv = r.ring_rop_mean > 0 ? std::sqrt(var) / r.ring_rop_mean : 0.0;
    r.ring_rop_max_over_min = lo > 0 ? hi / lo : (hi > 0 ? std::numeric_limits<double>::infinity() : 1.0);
  }
  double fx = 0, fy = 0, mx = 0, my = 0;
  for (std::size_t e = 0; e < g.sweeps.size(); ++e) {
    const Sweep& sw = g.sweeps[e];
    const double c = std::cos(sw.angle), sn = std::sin(sw.angle);
    const double H = s.sweep_tangential[e];
    const double radial = -H * std::tan(sw.side_rake);
    // −e_θ = (sin θ, −cos θ), e_r = (cos θ, sin θ)
    fx += H * sn + radial * c;
    fy += -H * c + radial * sn;
    const double Fv = sw.share * s.cutter_force[sw.cutter];
    mx += Fv * sw.centre_radius * c;
    my += Fv * sw.centre_radius * sn;
  }
  r.imbalance_x = fx;
  r.imbalance_y = fy;
  r.imbalance_force = std::hypot(fx, fy);
  r.imbalance_direction = std::atan2(fy, fx);
  r.imbalance_fraction = wob > 0 ? r.imbalance_force / wob : 0.0;
  r.force_centre_offset = wob > 0 ? std::hypot(mx, my) / wob : 0.0;
  r.force_centre_offset_fraction = r.force_centre_offset / g.bit_radius;
  const auto& cutters = model.layout().cutters;
  for (std::size_t i = 0; i < cutters.size(); ++i) {
    if (!cutters[i].exposure) continue;
    const double ratio = s.cutter_max_depth[i] / *cutters[i].exposure;
    r.max_depth_over_exposure = std::max(r.max_depth_over_exposure, ratio);
    if (ratio > 1.0) r.cutters_beyond_exposure.push_back(i);
  }
  return r;
}

}  // namespace drillsim::bit
