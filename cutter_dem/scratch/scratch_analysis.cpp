#include "cutter_dem/scratch/scratch_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace drillsim::dem::scratch {

namespace {

bool finite(const ScratchPoint& p) { return std::isfinite(p.specific_energy_Pa) && std::isfinite(p.depth_m); }

/// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i]; sy += y[i]; sxx += x[i] * x[i]; sxy += x[i] * y[i];
  }
  const double den = n * sxx - sx * sx;
  return den > 0 ? (n * sxy - sx * sy) / den : std::nan("");
}

}  // namespace

ScratchAnalysis analyse_scratch(const std::vector<ScratchPoint>& pts, double tol) {
  if (!(tol > 0 && tol < 1)) throw std::invalid_argument("scratch analysis: the tolerance must be in (0, 1)");
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (!(pts[i].depth_m > pts[i - 1].depth_m))
      throw std::invalid_argument("scratch analysis: the depths must be strictly increasing");
  std::size_t first = pts.size();
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (finite(pts[i])) { first = i; break; }
  if (first == pts.size()) throw std::invalid_argument("scratch analysis: no depth has a finite specific energy");

  ScratchAnalysis a;
  a.plateau_first = first;
  // The plateau: consecutive points (failed ones skipped) that agree with the shallowest.
  const ScratchPoint& p0 = pts[first];
  const double se0 = std::isfinite(p0.specific_energy_stderr_Pa) ? p0.specific_energy_stderr_Pa : 0.0;
  std::size_t end = first;  // one past the last plateau point
  std::vector<std::size_t> plateau;
  for (std::size_t k = first; k < pts.size(); ++k) {
    if (!finite(pts[k])) continue;
    const double sek = std::isfinite(pts[k].specific_energy_stderr_Pa) ? pts[k].specific_energy_stderr_Pa : 0.0;
    const double allowed = std::max(tol * std::fabs(p0.specific_energy_Pa), 2.0 * std::sqrt(se0 * se0 + sek * sek));
    if (std::fabs(pts[k].specific_energy_Pa - p0.specific_energy_Pa) > allowed) break;
    plateau.push_back(k);
    end = k + 1;
  }
  a.plateau_count = plateau.size();
  bool weighted = true;
  for (std::size_t k : plateau) weighted = weighted && pts[k].specific_energy_stderr_Pa > 0;
  double sw = 0, swe = 0, sz = 0;
  std::size_t nz = 0;
  for (std::size_t k : plateau) {
    const double se = pts[k].specific_energy_stderr_Pa;
    const double w = weighted ? 1.0 / (se * se) : 1.0;
    sw += w;
    swe += w * pts[k].specific_energy_Pa;
    if (std::isfinite(pts[k].drag_ratio)) { sz += pts[k].drag_ratio; ++nz; }
  }
  a.ductile_specific_energy_Pa = swe / sw;
  a.ductile_specific_energy_stderr_Pa = weighted ? 1.0 / std::sqrt(sw) : std::nan("");
  a.ductile_drag_ratio = nz ? sz / static_cast<double>(nz) : std::nan("");

  // The transition: the first point past the plateau below (1 − tol)·ε_p with every deeper one below too.
  const double threshold = (1.0 - tol) * a.ductile_specific_energy_Pa;
  a.transition_depth_m = std::nan("");
  a.brittle_exponent = std::nan("");
  std::size_t j = pts.size();
  for (std::size_t c = end; c < pts.size() && j == pts.size(); ++c) {
    if (!finite(pts[c]) || !(pts[c].specific_energy_Pa < threshold)) continue;
    bool stays = true;
    for (std::size_t k = c + 1; k < pts.size(); ++k) stays = stays && (!finite(pts[k]) || pts[k].specific_energy_Pa < threshold);
    if (stays) j = c;
  }
  if (j == pts.size()) {
    a.notes = fmt::format("no transition: the sweep ({:g} to {:g} m) never falls below {:g} x the plateau for good; "
                          "the plateau holds {} of {} depths", pts[first].depth_m, pts.back().depth_m, 1.0 - tol,
                          a.plateau_count, pts.size());
    return a;
  }
  std::size_t i = j;  // the last finite point before j (at or above the threshold)
  while (i > 0 && !finite(pts[--i])) {}
  const ScratchPoint &pi = pts[i], &pj = pts[j];
  const double li = std::log(pi.depth_m), lj = std::log(pj.depth_m);
  double f;  // fraction of the way from i to j in log d
  if (pj.specific_energy_Pa > 0 && pi.specific_energy_Pa > 0)
    f = (std::log(threshold) - std::log(pi.specific_energy_Pa)) /
        (std::log(pj.specific_energy_Pa) - std::log(pi.specific_energy_Pa));
  else
    f = (threshold - pi.specific_energy_Pa) / (pj.specific_energy_Pa - pi.specific_energy_Pa);
  a.transition_depth_m = std::exp(li + std::clamp(f, 0.0, 1.0) * (lj - li));
  std::vector<double> x, y;
  for (std::size_t k = j; k < pts.size(); ++k) {
    if (!finite(pts[k]) || !(pts[k].specific_energy_Pa > 0)) continue;
    x.push_back(std::log(pts[k].depth_m));
    y.push_back(std::log(pts[k].specific_energy_Pa));
  }
  if (x.size() >= 2) a.brittle_exponent = slope(x, y);
  a.notes = fmt::format("plateau over {} depth(s) from {:g} m; epsilon below {:g} x the plateau from {:g} m on",
                        a.plateau_count, pts[first].depth_m, 1.0 - tol, pj.depth_m);
  return a;
}

}  // namespace drillsim::dem::scratch
