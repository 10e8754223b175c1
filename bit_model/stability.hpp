#pragma once
// Stability and balance of a bit at one operating point (design/bit_model.md, "Stability and
// balance"), from a BitState:
//  - ring ROP spread over the cut rings: area-weighted coefficient of variation and max/min;
//  - rings no cutter covers (a core or ridge is left standing) and rings covered only in part (by
//    cutters' edges);
//  - lateral imbalance: the vector sum of each sweep's force in the plane of the bit face,
//        F_e = H_e (−e_θ(θ_e) − tan λ_e e_r(θ_e)),
//    the tangential drag opposing rotation plus the radial push from side rake (a positive side
//    rake throws the chips outward, so the rock pushes the cutter toward the axis), as a fraction of
//    the WOB; force-balanced ("anti-whirl") bits aim for a few percent;
//  - the offset of the centre of vertical force from the axis, |Σ F_e^v r_e e_r(θ_e)| / W;
//  - cutters whose depth of cut exceeds their exposure (buried cutter, balling risk).
#include <cstddef>
#include <vector>

#include "bit_model/bit_model.hpp"

namespace drillsim::bit {

struct StabilityReport {
  std::size_t cut_rings = 0;
  std::size_t uncovered_rings = 0;
  std::size_t edge_only_rings = 0;
  double ring_rop_mean = 0;          // m/s, area-weighted over cut rings
  double ring_rop_cv = 0;            // -, area-weighted std / mean over cut rings
  double ring_rop_max_over_min = 0;  // - (infinite when a cut ring does not advance)
  double imbalance_force = 0;        // N, |Σ F_e|
  double imbalance_fraction = 0;     // -, |Σ F_e| / W
  double imbalance_direction = 0;    // rad, direction of Σ F_e on the face
  double imbalance_x = 0, imbalance_y = 0;  // N
  double force_centre_offset = 0;    // m
  double force_centre_offset_fraction = 0;  // of R_b
  std::vector<std::size_t> cutters_beyond_exposure;
  double max_depth_over_exposure = 0;  // -, largest d / exposure over cutters that state one
};

StabilityReport assess_stability(const BitModel& model, const BitState& state, double wob);

}  // namespace drillsim::bit
