#pragma once
// The settled share of the WOB (design/bit_model.md, "Force distribution"): the forces F_i ≥ 0 with
// Σ F_i = W that make the ring ROPs as equal as possible,
//     minimise Φ(F) = Σ_k a_k (q_k(F) − q̄(F))²,   q̄ = Σ_k a_k q_k / Σ_k a_k,
// over the rings that are cut (a_k = A_k where some cutter sweeps ring k, else 0), with q_k the
// ring's depth per revolution (ROP_k = (N/60) q_k, so the answer does not depend on N except
// through the table's speed dependence).
//
// Method: projected Gauss–Newton with an active set. At the current share the ring depths are
// linearised, q(F + p) ≈ q + J p (J from the table's slopes along force), which turns Φ into the
// quadratic g·p + ½ pᵀ G p with G = Jᵀ A J − (Jᵀa)(aᵀJ)/Σa (the centring is exact) and g = Jᵀ A (q − q̄).
// That quadratic is minimised over Σ p = 0 and F + p ≥ 0 by a primal active-set method: on the free
// cutters the equality-constrained step comes from one Cholesky factorisation of G + μI and a Schur
// complement for the sum; a step that would make a force negative stops at the bound and fixes that
// cutter at zero; a fixed cutter whose multiplier says it wants force is freed again. A small
// Levenberg–Marquardt term μ (raised when a step does not lower Φ) keeps G + μI positive definite
// where J has no rank (cutters sharing rings exactly, cutters beyond the table's force range). A
// backtracking line search on the true Φ accepts each step. With a linear cutter law the model is
// exact and one outer iteration lands on the optimum.
#include <string>
#include <vector>

#include "bit_model/bit_model.hpp"

namespace drillsim::bit {

struct SettleOptions {
  int max_iterations = 40;
  double relative_tolerance = 1e-6;  // stop when an accepted step lowers Φ by less than this fraction
};

struct SettleResult {
  std::vector<double> forces;   // N, the settled share (sums to W)
  double objective_start = 0;   // Φ at the starting share (m⁴)
  double objective = 0;         // Φ at the settled share
  int iterations = 0;
  bool converged = false;
  std::size_t cutters_unloaded = 0;  // cutters the settled share leaves without force
  std::size_t active_set_steps = 0;  // equality-constrained solves in all
  std::size_t evaluations = 0;       // ring-depth evaluations (with or without Jacobian)
};

/// Ring-ROP equalisation objective Φ for the ring depths q (m per revolution).
double ring_spread_objective(const BitModel& model, const std::vector<double>& q);

/// Solves for the settled share at `op` (op.wob is W), starting from `start` (feasible: ≥ 0, sums
/// to W; the as-loaded share when empty).
SettleResult settle_forces(BitModel& model, const OperatingPoint& op, std::vector<double> start = {},
                           SettleOptions options = {});

}  // namespace drillsim::bit
