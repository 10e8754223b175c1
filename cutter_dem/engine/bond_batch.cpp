// The batched intact-bond law (bond_batch.hpp). Compiled, as contact_batch.cpp, with -fno-math-errno
// and -fno-trapping-math (cutter_dem/CMakeLists.txt): the selects below evaluate both sides (a
// division by d = 0 in a lane that then takes (1, 0)), no floating-point trap is ever enabled in
// drillsim, and neither option changes a rounded result.
#include "cutter_dem/engine/bond_batch.hpp"

#include <cmath>

#include "cutter_dem/engine/isa_dispatch.hpp"
#include "cutter_dem/engine/selected_contact.hpp"

namespace drillsim::dem {

namespace {

// The scalar bonded pair of world_forces.cpp for an intact bond, operation for operation; the
// comments name the scalar code each line mirrors.
template <bool kTrack, bool kShearDashpot, bool kBondDashpot>
__attribute__((always_inline)) inline void batch_body(const BondBatchInput& in, const BondBatchLaw& law,
                                                      std::size_t first, std::size_t n,
                                                      BondBatchOutput& __restrict out) {
  const double* __restrict x = in.x;
  const double* __restrict y = in.y;
  const double* __restrict vx = in.vx;
  const double* __restrict vy = in.vy;
  const double* __restrict om = in.omega;
  const double* __restrict rad = in.radius;
  const double* __restrict mass = in.mass;
  const double* __restrict inv_mass = in.inv_mass;
  const double* __restrict inv_inertia = in.inv_inertia;
  const std::uint32_t* __restrict bi = in.bi + first;
  const std::uint32_t* __restrict bj = in.bj + first;
  const PairCoefficients* __restrict coef = in.coef + first;
  const double* __restrict shear0 = in.shear + first;
  const BondProperties* __restrict props = in.props + first;
  const BondForces* __restrict forces = in.forces + first;
  const double inv_ratio = law.inv_stiffness_ratio, mu = law.friction, dt = law.dt;
  const double two_beta_s = 2.0 * law.shear_damping_ratio, two_beta = 2.0 * law.bond_damping_ratio;
  // The bonds' properties, transposed into arrays first: GCC does not vectorise loads from the
  // nine-field structure (a group of accesses that is not a power of 2).
  alignas(64) double kn_area[kBondBatch], ks_area[kBondBatch], kn_inertia[kBondBatch], b_area[kBondBatch],
      b_inertia[kBondBatch], b_radius[kBondBatch], b_tensile[kBondBatch], b_cohesion[kBondBatch], b_tan[kBondBatch];
  for (std::size_t s = 0; s < n; ++s) {
    const BondProperties& p = props[s];
    kn_area[s] = p.kn_area; ks_area[s] = p.ks_area; kn_inertia[s] = p.kn_inertia;
    b_area[s] = p.area; b_inertia[s] = p.inertia; b_radius[s] = p.radius;
    b_tensile[s] = p.tensile_strength; b_cohesion[s] = p.cohesion; b_tan[s] = p.tan_friction_angle;
  }
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t i = bi[s], j = bj[s];
    const double dx = x[j] - x[i], dy = y[j] - y[i], d2 = dx * dx + dy * dy;
    const double ri = rad[i], rj = rad[j], rs = ri + rj;
    const bool touching = d2 < rs * rs;
    const double sh0 = shear0[s];
    const bool ended = !touching & (sh0 != 0.0);  // the contact just ended: the scalar pair books it
    // pair_kinematics<Quotient>: n = (dx/d, dy/d), (1, 0) for d = 0
    const double dvx = vx[j] - vx[i], dvy = vy[j] - vy[i], spin = om[i] * ri + om[j] * rj;
    const double d = std::sqrt(d2);
    const bool apart = d > 0.0;
    const double qx = dx / d, qy = dy / d;
    const double nx = apart ? qx : 1.0, ny = apart ? qy : 0.0;
    const double tx = -ny, ty = nx;
    const double vn = dvx * nx + dvy * ny;
    const double vt = dvx * tx + dvy * ty - spin;
    // cached_coefficients
    const double kn = coef[s].kn, cn = coef[s].cn, ks = kn * inv_ratio;
    double cs = 0.0;
    if constexpr (kShearDashpot) {
      const double mi = mass[i], mj = mass[j], meff = mi * mj / (mi + mj);
      cs = two_beta_s * std::sqrt(meff * ks);
    }
    // linear_contact(R_i + R_j − d, v_n, v_t, shear, c, Δt), taken when the disks touch
    const SelectedContact c = selected_linear_contact<kTrack>(rs - d, vn, vt, sh0, kn, cn, ks, cs, mu, dt);
    // the bonded pair: normal = shear = 0, then the contact's when touching
    double normal = touching ? c.normal : 0.0;
    double shear = touching ? c.shear : 0.0;
    out.spring[s] = touching ? c.spring : sh0;
    if constexpr (kTrack) {
      out.slip[s] = touching ? c.slip : 0.0;
      out.dash_contact[s] = touching ? c.dash : 0.0;
    }
    // update_bond
    BondProperties p;
    p.radius = b_radius[s]; p.area = b_area[s]; p.inertia = b_inertia[s];
    p.kn_area = kn_area[s]; p.ks_area = ks_area[s]; p.kn_inertia = kn_inertia[s];
    p.tensile_strength = b_tensile[s]; p.cohesion = b_cohesion[s]; p.tan_friction_angle = b_tan[s];
    const double omega_rel = om[j] - om[i];
    BondForces f;
    f.normal = forces[s].normal - p.kn_area * vn * dt;
    f.shear = forces[s].shear + p.ks_area * vt * dt;
    f.moment = forces[s].moment + p.kn_inertia * omega_rel * dt;
    out.normal[s] = f.normal;
    out.shear[s] = f.shear;
    out.moment[s] = f.moment;
    out.ok[s] = static_cast<std::int64_t>(surely_intact(f, p) & !ended);
    normal += f.normal;
    shear += f.shear;
    double moment = f.moment;
    if constexpr (kBondDashpot) {
      // bond_dashpot(p, β, 1/(1/m_i + 1/m_j), 1/(1/I_i + 1/I_j), v_n, v_t, ω_j − ω_i, Δt)
      const double reduced_mass = 1.0 / (inv_mass[i] + inv_mass[j]);
      const double reduced_inertia = 1.0 / (inv_inertia[i] + inv_inertia[j]);
      const double bcn = two_beta * std::sqrt(reduced_mass * p.kn_area);
      const double bcs = two_beta * std::sqrt(reduced_mass * p.ks_area);
      const double bcr = two_beta * std::sqrt(reduced_inertia * p.kn_inertia);
      normal += -bcn * vn;
      shear += bcs * vt;
      moment += bcr * omega_rel;
      if constexpr (kTrack) out.dash_bond[s] = (bcn * vn * vn + bcs * vt * vt + bcr * omega_rel * omega_rel) * dt;
    } else if constexpr (kTrack) {
      out.dash_bond[s] = 0.0;
    }
    out.fx[s] = -normal * nx + shear * tx;
    out.fy[s] = -normal * ny + shear * ty;
    out.ti[s] = ri * shear + moment;
    out.tj[s] = rj * shear - moment;
  }
}

template <bool kTrack>
__attribute__((always_inline)) inline void batch_track(const BondBatchInput& in, const BondBatchLaw& law,
                                                       std::size_t first, std::size_t n, BondBatchOutput& out) {
  const bool shear_dashpot = law.shear_damping_ratio > 0.0, bond_dashpot = law.bond_damping_ratio > 0.0;
  if (shear_dashpot) {
    if (bond_dashpot) batch_body<kTrack, true, true>(in, law, first, n, out);
    else batch_body<kTrack, true, false>(in, law, first, n, out);
  } else {
    if (bond_dashpot) batch_body<kTrack, false, true>(in, law, first, n, out);
    else batch_body<kTrack, false, false>(in, law, first, n, out);
  }
}

#define DRILLSIM_BOND_BATCH_VARIANT(NAME, TARGET)                                                         \
  TARGET void NAME(const BondBatchInput& in, const BondBatchLaw& law, std::size_t first, std::size_t n, \
                   BondBatchOutput& out) {                                                                \
    if (law.track) batch_track<true>(in, law, first, n, out);                                             \
    else batch_track<false>(in, law, first, n, out);                                                      \
  }

DRILLSIM_BOND_BATCH_VARIANT(bond_batch_sse2, )
#if defined(__x86_64__) && defined(__GNUC__)
DRILLSIM_BOND_BATCH_VARIANT(bond_batch_avx2, __attribute__((target("avx2"))))
DRILLSIM_BOND_BATCH_VARIANT(bond_batch_avx512, __attribute__((target("avx512f"))))
#endif
#undef DRILLSIM_BOND_BATCH_VARIANT

using BondBatchFn = void (*)(const BondBatchInput&, const BondBatchLaw&, std::size_t, std::size_t, BondBatchOutput&);

BondBatchFn variant(const char* isa) {
#if defined(__x86_64__) && defined(__GNUC__)
  return isa_variant<BondBatchFn>(isa, bond_batch_sse2, bond_batch_avx2, bond_batch_avx512);
#else
  return isa_variant<BondBatchFn>(isa, bond_batch_sse2, bond_batch_sse2, bond_batch_sse2);
#endif
}

}  // namespace

void intact_bond_forces(const BondBatchInput& in, const BondBatchLaw& law, std::size_t first, std::size_t n,
                        BondBatchOutput& out) {
  static const BondBatchFn batch = variant(widest_isa());  // chosen once
  batch(in, law, first, n, out);
}

bool intact_bond_forces_with(const char* isa, const BondBatchInput& in, const BondBatchLaw& law, std::size_t first,
                             std::size_t n, BondBatchOutput& out) {
  if (!cpu_runs_isa(isa)) return false;
  variant(isa)(in, law, first, n, out);
  return true;
}

}  // namespace drillsim::dem
