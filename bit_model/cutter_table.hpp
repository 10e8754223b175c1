#pragma once
// A surrogate table prepared for the bit model's inner loop.
//
// An operating point needs d(f_i, V_k, P) and h(f_i, V_k, P) for every cutter i and every ring k it
// sweeps: thousands of look-ups. They share structure — P is the same for all, V_k depends only on
// the ring, f_i only on the cutter — so the table is reduced in the interpolator's own axis order
// (table_interpolation.hpp: BHP, then speed, then force), once per level:
//   set_bhp(P)        the (F, V) slice at P                          (when P changes)
//   set_speed(ω)      for every ring, the values along F at V_k = ω ρ̄_k (when ω or P changes)
//   force_basis(f)    per cutter, the weights of the F nodes         (per cutter and force)
// after which each look-up is four multiply-adds. The result equals TableInterpolator's answer for
// the same scheme (tested).
//
// Ranges. Near the axis V_k = ω ρ̄_k falls below any table's lowest speed; since the cut depth
// depends only weakly on V, those look-ups use the lowest tabulated speed and are counted
// (`low_speed_queries`), or are an error when the scene asks for that. Forces per unit width below
// the table's lowest force F_0 > 0 interpolate linearly from the origin (no force, no cut, no drag)
// to the first grid point — the physical limit, not a clamp (counted as `below_table_force_queries`).
// Speeds above the table, forces above it and a BHP outside it are errors, or counted clamps when
// clamping is allowed.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/surrogate_table.hpp"
#include "core/table_interpolation.hpp"

namespace drillsim::bit {

struct TableQueryCounts {
  std::size_t queries = 0;                    // cutter-ring look-ups
  // Look-ups outside the table, by axis and side (each is counted once per axis it leaves):
  std::size_t below_table_force_queries = 0;  // force per width below F_0: line from the origin (extrapolated)
  std::size_t clamped_force_queries = 0;      // force per width above the table, clamped
  std::size_t low_speed_queries = 0;          // ring speed below the table: lowest speed used
  std::size_t clamped_speed_queries = 0;      // ring speed above the table, clamped
  std::size_t clamped_bhp_low_queries = 0;    // BHP below the table, clamped
  std::size_t clamped_bhp_high_queries = 0;   // BHP above the table, clamped
  std::size_t clamped_bhp_queries = 0;        // both sides
  std::size_t off_table_queries = 0;          // look-ups with at least one axis outside the table
  // The bit's rotary work rate Σ h O V over the look-ups (W), and the part of it from look-ups
  // outside the table: their ratio is the share of the bit's work that the table does not cover.
  double power = 0.0;            // W
  double off_table_power = 0.0;  // W
  // A table made from scratches: look-ups below its shallowest scratch's thrust, which read the line
  // from the origin (an assumption, not a scratch), and their share of the work (W).
  std::size_t below_scratch_queries = 0;
  double below_scratch_power = 0.0;
  // ... and above its deepest scratch's thrust, which hold that scratch's values (a lower bound).
  std::size_t above_scratch_queries = 0;
  double above_scratch_power = 0.0;
  void add(const TableQueryCounts& o);
  std::size_t clamped() const { return clamped_speed_queries + clamped_force_queries + clamped_bhp_queries; }
  /// off_table_power / power (0 when the bit does no work).
  double off_table_work_fraction() const { return power > 0 ? off_table_power / power : 0.0; }
  double below_scratch_work_fraction() const { return power > 0 ? below_scratch_power / power : 0.0; }
  double above_scratch_work_fraction() const { return power > 0 ? above_scratch_power / power : 0.0; }
};

struct TableRangePolicy {
  bool clamp = false;            // allow clamping of force, speed (above) and BHP, counted
  bool low_speed_clamp = true;   // near-axis rings below the table's speeds use its lowest speed
};

/// Weights of the force nodes for one force per unit width: value = c[0] y[j0] + c[1] y[j1]
/// + c[2] m[j0] + c[3] m[j1] (m: node slopes along F, used by the cubic scheme only), and the
/// same with dc for d(value)/df.
struct ForceBasis {
  std::uint32_t j0 = 0, j1 = 0;
  bool cubic = false;
  int side = 0;  // -1 below F_0 (origin line), +1 clamped above, 0 inside
  double c[4] = {0, 0, 0, 0};
  double dc[4] = {0, 0, 0, 0};
};

class CutterTable {
 public:
  /// `table` must have the force and speed axes and optionally BHP (pin others first: pin_axes).
  CutterTable(SurrogateTable table, std::optional<double> back_rake, InterpolationScheme scheme, TableRangePolicy policy);

  const SurrogateTable& table() const { return table_; }
  const std::optional<double>& back_rake() const { return back_rake_; }
  InterpolationScheme scheme() const { return scheme_; }
  double force_min() const { return F_.front(); }
  double force_max() const { return F_.back(); }
  double speed_min() const { return V_.front(); }
  double speed_max() const { return V_.back(); }
  bool has_bhp_axis() const { return pa_.has_value(); }

  /// Prepares the (F, V) slice at BHP P (no work when P is unchanged). A P outside the table uses
  /// the edge; bhp_side() says which side (the bit model refuses it, naming a cutter, unless clamping
  /// is allowed).
  void set_bhp(double P);
  /// Prepares every ring's values along F at V_k = ω ρ̄_k (no work when ω and P are unchanged).
  /// Which rings were below or above the table's speeds is kept for counting per cutter.
  void set_speed(double omega, const std::vector<double>& mid_radius);
  /// The force basis for f (N/m); `lookups` is the number of rings it will be used for (counting).
  /// With `silent_clamp`, a force above the table is clamped without error or count (for trial
  /// points of the settled-share solver).
  ForceBasis force_basis(double f, std::size_t lookups, TableQueryCounts& counts, bool silent_clamp = false) const;

  // Ring slices, [K][nF] row-major: depth, horizontal force, and their slopes along F (cubic only).
  const double* depth_row(std::size_t k) const { return &D_[k * nF_]; }
  const double* horizontal_row(std::size_t k) const { return &H_[k * nF_]; }
  const double* depth_slope_row(std::size_t k) const { return &MD_[k * nF_]; }
  const double* horizontal_slope_row(std::size_t k) const { return &MH_[k * nF_]; }
  /// The ring speed actually used (after the near-axis and range rules).
  double ring_speed(std::size_t k) const { return Vk_[k]; }
  /// Rings first..last (inclusive) whose speed was below the table / above it (clamped) / above it
  /// with clamping not allowed (an error for any cutter that sweeps them).
  std::size_t low_speed_rings(std::size_t first, std::size_t last) const { return low_[last + 1] - low_[first]; }
  std::size_t high_speed_rings(std::size_t first, std::size_t last) const { return high_[last + 1] - high_[first]; }
  std::size_t forbidden_rings(std::size_t first, std::size_t last) const { return bad_[last + 1] - bad_[first]; }
  bool bhp_clamped() const { return bhp_side_ != 0; }
  int bhp_side() const { return bhp_side_; }   // -1 below the table's BHPs, +1 above, 0 inside
  double bhp() const { return bhp_; }
  double bhp_min() const;
  double bhp_max() const;
  bool clamp_allowed() const { return policy_.clamp; }
  /// A table made from scratches: the thrust of its shallowest knot at the current BHP (N/m; the
  /// largest over the table's speeds, interpolated linearly in BHP, the edge outside), below which
  /// its values are the line from the origin; and of its deepest knot (the smallest over the
  /// speeds), above which they hold that knot's. 0 for other tables.
  double scratch_floor() const { return scratch_floor_; }
  double scratch_ceiling() const { return scratch_ceiling_; }
  /// The cut threshold on rings first..last at the current speed and BHP (N/m): the lowest force per
  /// unit width above which the table cuts (a positive depth) at every tabulated force of some ring,
  /// linear from the last node that does not cut. 0 when every node cuts (and so the line from the
  /// origin); infinity when the top force does not cut on any of the rings.
  double cut_threshold(std::size_t first, std::size_t last) const;

 private:
  double scratch_knot_thrust_at(double P, bool deepest) const;
  SurrogateTable table_;
  std::optional<double> back_rake_;
  InterpolationScheme scheme_;
  TableRangePolicy policy_;
  std::size_t fa_ = 0, va_ = 0;
  std::optional<std::size_t> pa_;
  std::vector<double> F_, V_;
  std::size_t nF_ = 0, nV_ = 0;
  double bhp_ = 0.0;
  bool have_bhp_ = false;
  int bhp_side_ = 0;
  double scratch_floor_ = 0.0, scratch_ceiling_ = 0.0;
  double omega_ = -1.0;
  std::vector<double> SD_, SH_, SMD_, SMH_;  // BHP slice [nF][nV] and slopes along V
  std::vector<double> D_, H_, MD_, MH_;      // ring slices [K][nF] and slopes along F
  std::vector<double> Vk_;
  std::vector<std::size_t> low_, high_, bad_;  // prefix counts over rings
};

}  // namespace drillsim::bit
