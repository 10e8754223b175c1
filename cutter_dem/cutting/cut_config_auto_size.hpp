#pragma once
// `specimen.size: auto` (docs/cutting.md "Scene keys", docs/fidelity.md "Specimen length and depth
// relative to the cut depth"): the specimen's depth and length from the expected depth of cut d_e.
//
//   d_e = loading.depth                              (control: depth, a scratch)
//   d_e = F / (ζ · σ̄_c),  ζ = 0.5                   (control: force; F the largest force the cut
//                                                    will see, per metre of cutter width)
// The force estimate is Detournay & Defourny's (1992) cutting law F_n = ζ ε d per unit width with
// the intrinsic specific energy ε ≈ UCS (Richard, Detournay et al. 1998/2012), and the UCS stood for
// by the bonds' mean tensile strength σ̄_c (the DEM's UCS is 1.1–1.25 σ̄_c for the default material,
// docs/dem_calibration.md). ζ = 0.5 is the low end of the 0.5–0.9 measured, and the pressure's
// hold-down is left out, so d_e errs deep: the specimen errs large.
//
//   depth  D = max(depth_multiple · d_e, min_depth)                 defaults 3 (force) or 7 (depth), 10 R_max
//   length L = max(length_multiple · d_e, min_length,               defaults 10, 40 R_max
//                  start_offset + front reach of the cutter + travel + 6 R_max)
// (travel: stop.cut_length, else the fastest speed × stop.duration: the cut must fit, as
// CutSetup::validate() asks, with a margin of two grains more). Both are rounded up to a whole
// millimetre (readable, and nearby forces share a cached specimen).
// The depth multiple's default depends on the control: under force control d_e errs deep, and 3 d_e
// matched a specimen twice as deep (docs/fidelity.md, "Stopping rules"); a scratch's d_e is its depth
// exactly, and at 30 MPa a specimen 5 × the 3 mm cut deep lost the thrust (39 against ~350 kN/m, the
// fluid pushing the cutter up through the thin rock below it) while 6.7 × and deeper agreed with 20 ×
// (docs/fidelity.md, "Specimen depth"): 7 for a scratch (decision 111).
#include "cutter_dem/cutting/cut_setup.hpp"

namespace drillsim::dem::cutting {

struct AutoSpecimenSize {
  double depth_multiple = 0.0;    // specimen depth / d_e; 0: the control's default (below)
  double length_multiple = 10.0;  // specimen length / d_e (at least)
  double min_depth = 0.0;         // m; 0: 10 R_max
  double min_length = 0.0;        // m; 0: 40 R_max
};

/// The default depth multiples (see above).
inline constexpr double kAutoDepthMultipleForce = 3.0;
inline constexpr double kAutoDepthMultipleScratch = 7.0;
/// The depth multiple a rule gives the cut `s`: its own, or the control's default.
inline double auto_depth_multiple(const CutSetup& s, const AutoSpecimenSize& a) {
  if (a.depth_multiple > 0) return a.depth_multiple;
  return s.control == CutControl::Depth ? kAutoDepthMultipleScratch : kAutoDepthMultipleForce;
}

/// ζ of the force-control estimate (see above).
inline constexpr double kAutoSizeDragRatio = 0.5;

/// The expected depth of cut d_e, m: the held depth (control: depth), or F / (ζ σ̄_c) at force F, N/m.
double expected_cut_depth(const CutSetup& s, double force_N_per_m);

/// The auto-sized specimen of the cut `s` at force F (N/m) and fastest speed V (m/s): `s.specimen`
/// with its length and depth replaced.
SpecimenBox auto_specimen_box(const CutSetup& s, const AutoSpecimenSize& a, double force_N_per_m,
                              double speed_m_per_s);

}  // namespace drillsim::dem::cutting
