#pragma once
// The ductile plateau and the ductile–brittle transition of a scratch sweep (docs/scratch.md).
//
// A sharp cutter scratching rock at depth d: at small d the rock fails in a ductile mode and the
// intrinsic specific energy ε = F_h/(w d) is a constant close to the UCS, independent of d;
// past a transition depth of the order of (K_Ic/UCS)² the cut chips (brittle) and ε falls with
// depth, roughly as d^(−1/2) (linear elastic fracture mechanics: F_h ∝ K_Ic √d).
// Sources: E. Detournay and P. Defourny (1992), "A phenomenological model for the drilling action
// of drag bits", Int. J. Rock Mech. Min. Sci. 29(1) 13–23; T. Richard, F. Dagrain, E. Poyol and
// E. Detournay (2012), "Rock strength determination from scratch tests", Eng. Geol. 147–148, 91–100.
//
// The rule (pure, no I/O):
//  * plateau: from the shallowest finite point 0, the consecutive points k whose ε agree with ε_0:
//    |ε_k − ε_0| ≤ max(tol·ε_0, 2·√(se_0² + se_k²)) (a relative tolerance, or two combined
//    standard errors where the points are noisier than that); the first that does not ends it;
//  * ductile_specific_energy = the plateau's inverse-variance weighted mean of ε (plain mean when a
//    standard error is zero or missing); ductile_drag_ratio = the plain mean of ζ over the plateau;
//  * transition: the first depth past the plateau with ε < (1 − tol)·ε_plateau such that every
//    deeper finite point is below that too (ε keeps falling, not a noisy dip); transition_depth is
//    where ε crosses (1 − tol)·ε_plateau, interpolated linearly in (log d, log ε) between the last
//    point above and that one. For an exact d^(−1/2) branch meeting the plateau at d*, this is
//    (1 − tol)^(−2)·d* (1.78 d* for tol 0.25): where the drop is clear, not its onset.
//  * brittle_exponent: the least-squares slope of log ε against log d over the points from the
//    transition on (needs two; about −1/2 for the LEFM branch).
// No transition (the sweep never leaves the plateau, or ε comes back up): transition_depth NaN.
#include <string>
#include <vector>

namespace drillsim::dem::scratch {

struct ScratchPoint {
  double depth_m = 0;                    // d, depth of cut
  double specific_energy_Pa = 0;         // ε = F_h/(w d); NaN for a failed case
  double specific_energy_stderr_Pa = 0;  // its standard error (batch means)
  double drag_ratio = 0;                 // ζ = F_v/F_h
};

struct ScratchAnalysis {
  double ductile_specific_energy_Pa = 0;  // weighted mean ε over the plateau
  double ductile_specific_energy_stderr_Pa = 0;  // its standard error (NaN when the weights are plain)
  double ductile_drag_ratio = 0;          // mean ζ over the plateau
  std::size_t plateau_first = 0, plateau_count = 0;  // indices into the (ascending) points
  double transition_depth_m = 0;          // NaN: no transition in the sweep
  double brittle_exponent = 0;            // d log ε / d log d past the transition; NaN with < 2 points
  std::string notes;                      // what the rule found, in words
};

/// The analysis of points sorted by increasing depth. `tolerance` is the relative tol (0 < tol < 1).
/// Throws std::invalid_argument when the depths are not increasing or no point is finite.
ScratchAnalysis analyse_scratch(const std::vector<ScratchPoint>& points, double tolerance = 0.25);

}  // namespace drillsim::dem::scratch
