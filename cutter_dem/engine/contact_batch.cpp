// The batched contact law (contact_batch.hpp). This file is compiled with -fno-math-errno (sqrt is
// then the bare instruction, as sqrt_nonneg is) and -fno-trapping-math (the selects below may
// evaluate both sides: no floating-point trap is ever enabled in drillsim, and neither option
// changes a rounded result), so that GCC vectorises the loop (cutter_dem/CMakeLists.txt).
#include "cutter_dem/engine/contact_batch.hpp"

#include <cmath>

#include "cutter_dem/engine/isa_dispatch.hpp"
#include "cutter_dem/engine/selected_contact.hpp"

namespace drillsim::dem {

namespace {

// The law of contact_force in world_forces.cpp (pair_kinematics<Reciprocal> + linear_contact with
// cached_coefficients), operation for operation; the comments name the scalar code each line mirrors.
template <bool kTrack, bool kShearDashpot>
__attribute__((always_inline)) inline void batch_body(const ContactBatchInput& in, const ContactBatchLaw& law,
                                                      const std::uint32_t* __restrict pairs, std::size_t n,
                                                      ContactBatchOutput& __restrict out) {
  const double* __restrict x = in.x;
  const double* __restrict y = in.y;
  const double* __restrict vx = in.vx;
  const double* __restrict vy = in.vy;
  const double* __restrict om = in.omega;
  const double* __restrict rad = in.radius;
  const double* __restrict mass = in.mass;
  const std::uint32_t* __restrict pi = in.pi;
  const std::uint32_t* __restrict pj = in.pj;
  const PairCoefficients* __restrict coef = in.coef;
  const double* __restrict shear = in.shear;
  const double inv_ratio = law.inv_stiffness_ratio, mu = law.friction, dt = law.dt;
  const double two_beta_s = 2.0 * law.shear_damping_ratio;
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t q = pairs[s], i = pi[q], j = pj[q];
    const double dx = x[j] - x[i], dy = y[j] - y[i], d2 = dx * dx + dy * dy;
    const double ri = rad[i], rj = rad[j], rs = ri + rj;
    const double dvx = vx[j] - vx[i], dvy = vy[j] - vy[i], spin = om[i] * ri + om[j] * rj;
    // pair_kinematics<Reciprocal>: n = (dx, dy)/d by one reciprocal, (1, 0) for d = 0
    const double d = std::sqrt(d2);
    const bool apart = d > 0.0;
    const double inv_d = 1.0 / d;
    const double nx = apart ? dx * inv_d : 1.0, ny = apart ? dy * inv_d : 0.0;
    const double tx = -ny, ty = nx;
    const double vn = dvx * nx + dvy * ny;
    const double vt = dvx * tx + dvy * ty - spin;
    // cached_coefficients
    const double kn = coef[q].kn, cn = coef[q].cn, ks = kn * inv_ratio;
    double cs = 0.0;
    if constexpr (kShearDashpot) {
      const double mi = mass[i], mj = mass[j], meff = mi * mj / (mi + mj);
      cs = two_beta_s * std::sqrt(meff * ks);
    }
    // linear_contact(R_i + R_j − d, v_n, v_t, shear, c, Δt); every comparison taken, then selected
    const SelectedContact c = selected_linear_contact<kTrack>(rs - d, vn, vt, shear[q], kn, cn, ks, cs, mu, dt);
    const double normal = c.normal, sh = c.shear;
    out.fx[s] = -normal * nx + sh * tx;
    out.fy[s] = -normal * ny + sh * ty;
    out.ti[s] = ri * sh;
    out.tj[s] = rj * sh;
    out.spring[s] = c.spring;
    if constexpr (kTrack) {
      out.slip[s] = c.slip;
      out.dash[s] = c.dash;
    }
  }
}

#define DRILLSIM_BATCH_VARIANT(NAME, TARGET)                                                                    \
  TARGET void NAME(const ContactBatchInput& in, const ContactBatchLaw& law, const std::uint32_t* pairs,         \
                   std::size_t n, ContactBatchOutput& out) {                                                    \
    if (law.track) {                                                                                            \
      if (law.shear_damping_ratio > 0.0) batch_body<true, true>(in, law, pairs, n, out);                        \
      else batch_body<true, false>(in, law, pairs, n, out);                                                     \
    } else {                                                                                                    \
      if (law.shear_damping_ratio > 0.0) batch_body<false, true>(in, law, pairs, n, out);                       \
      else batch_body<false, false>(in, law, pairs, n, out);                                                    \
    }                                                                                                           \
  }

DRILLSIM_BATCH_VARIANT(batch_sse2, )
#if defined(__x86_64__) && defined(__GNUC__)
DRILLSIM_BATCH_VARIANT(batch_avx2, __attribute__((target("avx2"))))
DRILLSIM_BATCH_VARIANT(batch_avx512, __attribute__((target("avx512f"))))
#endif
#undef DRILLSIM_BATCH_VARIANT

using BatchFn = void (*)(const ContactBatchInput&, const ContactBatchLaw&, const std::uint32_t*, std::size_t,
                         ContactBatchOutput&);

BatchFn variant(const char* isa) {
#if defined(__x86_64__) && defined(__GNUC__)
  return isa_variant<BatchFn>(isa, batch_sse2, batch_avx2, batch_avx512);
#else
  return isa_variant<BatchFn>(isa, batch_sse2, batch_sse2, batch_sse2);
#endif
}

}  // namespace

void touching_pair_forces(const ContactBatchInput& in, const ContactBatchLaw& law, const std::uint32_t* pairs,
                          std::size_t n, ContactBatchOutput& out) {
  static const BatchFn batch = variant(widest_isa());  // chosen once
  batch(in, law, pairs, n, out);
}

const char* contact_batch_isa() { return widest_isa(); }

bool touching_pair_forces_with(const char* isa, const ContactBatchInput& in, const ContactBatchLaw& law,
                               const std::uint32_t* pairs, std::size_t n, ContactBatchOutput& out) {
  if (!cpu_runs_isa(isa)) return false;
  variant(isa)(in, law, pairs, n, out);
  return true;
}

}  // namespace drillsim::dem
