#pragma once
// Rings and overlaps (design/bit_model.md, "Rings and overlap"), computed once per layout and ring
// count K and reused by every operating point.
//
// [0, R_b] is cut into K rings of width Δρ = R_b / K; ring k has mid radius ρ̄_k = (k + ½) Δρ and
// area A_k = 2π ρ̄_k Δρ (Σ A_k = π R_b² exactly). Cutter i sweeps [a_i, b_i] = [r_i − w_i/2,
// r_i + w_i/2]; its overlap with ring k is O_ik = |[a_i, b_i] ∩ [ρ_k, ρ_k + Δρ]|. A cutter whose
// annulus crosses the axis (a_i < 0) becomes two half-cutters on opposite sides of the axis, each
// of width w_i/2 centred at w_i/4 (so each sweeps [0, w_i/2]) and carrying half the force, which
// keeps the force per unit width of the whole cutter. The model works with these "sweeps"
// (one per cutter, two for an axis-crossing one).
#include <cstddef>
#include <vector>

#include "bit_model/bit_layout.hpp"

namespace drillsim::bit {

/// One swept annulus: a whole cutter, or one half of an axis-crossing cutter.
struct Sweep {
  std::size_t cutter = 0;         // index of the layout cutter it belongs to
  double share = 1.0;             // fraction of the cutter's vertical force it carries (1 or ½)
  double width = 0.0;             // m, w (or w/2 for a half)
  double centre_radius = 0.0;     // m
  double angle = 0.0;             // rad (a half-cutter's second half is at angle + π)
  double side_rake = 0.0;         // rad
  std::size_t first_ring = 0;     // rings first_ring .. first_ring + overlap.size() - 1
  std::vector<double> overlap;    // m, O_ik for those rings
};

/// How a ring is covered by the union of the annuli.
enum class RingCover { uncovered, edge_only, covered };

struct RingGeometry {
  double bit_radius = 0.0;                // m
  std::size_t ring_count = 0;             // K
  double ring_width = 0.0;                // m, Δρ
  std::vector<double> mid_radius;         // m, ρ̄_k
  std::vector<double> area;               // m², A_k
  std::vector<Sweep> sweeps;
  std::vector<int> passes;                // sweeps touching ring k (cutter passes per revolution)
  std::vector<double> coverage;           // fraction of ring k covered by the union of annuli, [0, 1]
  std::vector<RingCover> cover;
  std::vector<std::size_t> split_cutters; // layout cutters split into two halves at the axis
  std::size_t uncovered_rings() const;
  std::size_t edge_only_rings() const;
};

/// Precomputes rings, overlaps and coverage. The layout must be valid (BitLayout::validate).
RingGeometry build_ring_geometry(const BitLayout& layout, std::size_t ring_count);

}  // namespace drillsim::bit
