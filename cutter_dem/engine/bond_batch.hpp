#pragma once
// The forces of a batch of consecutive bonded pairs whose bond is intact, computed in one loop that
// the compiler vectorises (decision 99): the same law and the same floating-point operations, in the
// same order per pair, as the scalar bonded pair of world_forces.cpp for an intact bond —
// pair_kinematics<NormalRounding::Quotient>, linear_contact with the pair's cached k_n, c_n when the
// disks overlap, update_bond and, with a bond damping ratio, bond_dashpot (bond_law.hpp) — hence the
// same bits, but with every branch written as a select.
//
// Each pair also gets a flag `ok`: the pair is an intact bond's that needs nothing but this — its
// bond surely does not fail this step (surely_intact below) and its contact did not just end (a
// contact that ended books its spring's energy with the unbatched contact_coefficients). The caller
// (world_forces.cpp) takes the batch's result for a pair whose state is BondState::Intact and whose
// flag is set, and runs the scalar bonded pair for every other (a bond that may fail, the faces of a
// broken bond, a broken pair), then adds the forces onto the particles in bond order, as before.
//
// Compiled, as contact_batch.cpp, for SSE2, AVX2 and AVX-512 without fused multiply-add, the widest
// picked once at start-up (isa_dispatch.hpp, decision 92): every variant gives the same bits.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "cutter_dem/engine/bond_law.hpp"
#include "cutter_dem/engine/contact_batch.hpp"

namespace drillsim::dem {

/// True when the bond certainly does not fail this step, judged without a division: bond_failure's
/// two criteria multiplied through by A·I (tensile) and A (shear), both positive,
///   −F̄_n I + |M̄| R̄ A < σ̄_c A I,      |F̄_s| < c̄ A + F̄_n tan φ̄,
/// with a relative margin far above the few ulps by which these products and bond_failure's
/// quotients can differ: a bond that passes would pass bond_failure too, and any other goes to
/// bond_failure itself (so the failure decision is bond_failure's, bit for bit).
/// (The two tests are joined by `&`, not `&&`: the same value, and no branch in the batched loop.)
inline bool surely_intact(const BondForces& f, const BondProperties& p) {
  constexpr double kMargin = 1e-12;  // relative; the two routes differ by ~1e-15
  const double area_inertia = p.area * p.inertia;
  const double sn = -f.normal * p.inertia, sm = std::fabs(f.moment) * p.radius * p.area;
  const double limit_t = p.tensile_strength * area_inertia;
  const bool tensile_ok = sn + sm + kMargin * (std::fabs(sn) + sm + std::fabs(limit_t)) < limit_t;
  const double tau = std::fabs(f.shear), limit_s = p.cohesion * p.area + f.normal * p.tan_friction_angle;
  const bool shear_ok =
      tau + kMargin * (tau + std::fabs(p.cohesion * p.area) + std::fabs(f.normal * p.tan_friction_angle)) < limit_s;
  return tensile_ok & shear_ok;  // false for NaN or overflow too: then bond_failure decides
}

inline constexpr std::size_t kBondBatch = 64;  // bonded pairs per batch (its arrays stay in L1)

/// The particle arrays and bond lists a batch reads (world.hpp).
struct BondBatchInput {
  const double *x, *y, *vx, *vy, *omega, *radius, *mass, *inv_mass, *inv_inertia;
  const std::uint32_t *bi, *bj;   // the bonds' partners (storage slots)
  const PairCoefficients* coef;   // per bond: its pair's contact k_n, c_n
  const double* shear;            // per bond: its pair's contact shear spring before the step
  const BondProperties* props;    // per bond
  const BondForces* forces;       // per bond: the bond's forces before the step
};

/// The contact model's and the bonds' parameters for the batch.
struct BondBatchLaw {
  double inv_stiffness_ratio = 0.0;  // 1/κ of the contact
  double friction = 0.0;             // μ of the contact
  double shear_damping_ratio = 0.0;  // β_s of the contact, 0 for none
  double bond_damping_ratio = 0.0;   // β of the bond dashpots (bond_dashpot), 0 for none
  double dt = 0.0;                   // s
  bool track = false;                // fill slip, dash_contact, dash_bond (energy tracking)
};

/// Per bonded pair of the batch, as if its bond were intact: the force on i (on j the opposite), N/m,
/// the torques on i and j, the contact's new shear spring, the bond's new forces, and (with `track`)
/// the energies of the contact's slip, of its dashpots and of the bond's dashpots, J/m (0 where the
/// disks do not overlap or the bond has no dashpot). ok[s] is 1 when the result stands (see above).
struct BondBatchOutput {
  alignas(64) double fx[kBondBatch], fy[kBondBatch], ti[kBondBatch], tj[kBondBatch], spring[kBondBatch];
  alignas(64) double normal[kBondBatch], shear[kBondBatch], moment[kBondBatch];
  alignas(64) double slip[kBondBatch], dash_contact[kBondBatch], dash_bond[kBondBatch];
  alignas(64) std::int64_t ok[kBondBatch];
};

/// The forces of bonds first .. first + n − 1 (n <= kBondBatch) as intact bonds.
void intact_bond_forces(const BondBatchInput& in, const BondBatchLaw& law, std::size_t first, std::size_t n,
                        BondBatchOutput& out);

/// For tests: run the variant for `isa` ("avx512", "avx2", "sse2"); false when the processor lacks it.
bool intact_bond_forces_with(const char* isa, const BondBatchInput& in, const BondBatchLaw& law, std::size_t first,
                             std::size_t n, BondBatchOutput& out);

}  // namespace drillsim::dem
