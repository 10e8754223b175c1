#pragma once
// A broken bond's interface (pure functions): after a parallel bond fails, its two faces of length
// 2R̄ stay in place and go on carrying compression, bending through that compression, and
// friction — never tension. This is the unbonded element of Potyondy's flat-jointed model
// (Potyondy 2012, "A flat-jointed bonded-particle material for hard rock", 46th US Rock Mech.
// Symp., ARMA 12-501; PFC's flat joint), written here as one continuous interface: a broken
// interface resists the rolling of the grains it joined, as the flat faces of angular grains do,
// where a disk pair without it rolls freely. Disks with parallel bonds and free rolling after
// breakage give UCS/BTS ≈ 4–5 whatever their micro-parameters (docs/cutting.md); a broken
// interface that still resists rolling is what Potyondy reports raises it toward rocks' 8–15+.
//
// The interface keeps the bond's elastic measures of relative motion (the bond's incremental
// F̄_n, M̄ go on accumulating: bond_law.hpp, update_bond), so the intact bond's stress on the face
// at s ∈ [−R̄, R̄] (compression positive, s along the face) is
//   σ(s) = F̄_n/A + M̄ s/I          (A = 2R̄ t, I = (2/3) R̄³ t, t = 1 m)
// and the broken interface carries only its compressive part σ⁺ = max(0, σ):
//   N = ∫ σ⁺ ds,   M = sign(M̄) ∫ σ⁺ |s| … (written with g = |M̄|/I ≥ 0 and f = F̄_n/A):
//   lo = clamp(−f/g, −R̄, R̄)  (lo = −R̄ when g = 0 and f > 0; lo = R̄ when f + g R̄ ≤ 0)
//   N = f (R̄ − lo) + g (R̄² − lo²)/2,   |M| = f (R̄² − lo²)/2 + g (R̄³ − lo³)/3
// which is the intact bond's F̄_n, M̄ when the whole face is in compression (lo = −R̄). These are
// the derivatives of the stored energy W = (1/2k̄_n) ∫ (σ⁺)² ds, so the interface is elastic in
// the normal direction and in bending. Shear: a spring k̄_s A capped by Coulomb friction,
// |S| ≤ μ_i N. The interface is gone (the pair becomes a plain contact) when the face's most
// closed edge has opened by more than `opening_limit` · R̄: the faces no longer mate.
#include <algorithm>
#include <cmath>

#include "cutter_dem/engine/bond_law.hpp"

namespace drillsim::dem {

/// What a broken bond leaves behind (one setting for the world's bonds).
struct BondInterfaceModel {
  bool enabled = false;        // false: a broken bond leaves only its pair's disk contact (P&C 2004)
  double friction = 0.5;       // μ_i of the faces
  double opening_limit = 0.1;  // the faces part when the most closed edge has opened by this × R̄
};

/// The compressive resultants of the interface: N ≥ 0 (N/m) and M on i (N m/m, M̄'s sign).
struct InterfaceLoad {
  double normal = 0.0;
  double moment = 0.0;
};

/// N and M of the no-tension interface from the bond's elastic measures F̄_n (N/m), M̄ (N m/m).
inline InterfaceLoad interface_load(double bond_normal, double bond_moment, const BondProperties& p) {
  const double r = p.radius;
  const double f = bond_normal / p.area;            // mean compressive stress, Pa
  const double g = std::fabs(bond_moment) / p.inertia;  // stress gradient along the face, Pa/m
  InterfaceLoad out;
  if (f + g * r <= 0.0) return out;  // the whole face is open
  const double lo = f - g * r >= 0.0 ? -r : -f / g;  // start of the compressed part (g > 0 here if f < g r)
  const double r2 = r * r - lo * lo, r3 = r * r * r - lo * lo * lo;
  out.normal = f * (r - lo) + 0.5 * g * r2;
  const double m = 0.5 * f * r2 + g * r3 / 3.0;
  out.moment = bond_moment < 0.0 ? -m : m;
  return out;
}

/// Strain energy of the interface's normal part, J/m: (1/2k̄_n) ∫_lo^R̄ (f + g s)² ds, k̄_n = k̄_nA/A.
inline double interface_normal_energy(double bond_normal, double bond_moment, const BondProperties& p) {
  const double r = p.radius;
  const double f = bond_normal / p.area, g = std::fabs(bond_moment) / p.inertia;
  if (f + g * r <= 0.0) return 0.0;
  const double lo = f - g * r >= 0.0 ? -r : -f / g;
  const double integral = f * f * (r - lo) + f * g * (r * r - lo * lo) + g * g * (r * r * r - lo * lo * lo) / 3.0;
  const double kn = p.kn_area / p.area;  // Pa/m
  return 0.5 * integral / kn;
}

/// Opening of the face's most closed edge, m (≤ 0 while any of it is in compression).
inline double interface_opening(double bond_normal, double bond_moment, const BondProperties& p) {
  const double kn = p.kn_area / p.area;
  return -(bond_normal / p.area + std::fabs(bond_moment) / p.inertia * p.radius) / kn;
}

/// The interface's shear spring after one step: trial S + k̄_sA v_t Δt, capped at μ_i N.
struct InterfaceShear {
  double shear = 0.0;  // S on i along t, N/m
  double slip_energy = 0.0;  // dissipated by the cap this step, J/m
};
inline InterfaceShear interface_shear(double shear_prev, double normal, double vt, double dt,
                                      const BondProperties& p, double friction) {
  const double trial = shear_prev + p.ks_area * vt * dt;
  const double cap = friction * normal;
  InterfaceShear s;
  s.shear = std::clamp(trial, -cap, cap);
  if (trial != s.shear) s.slip_energy = (std::fabs(trial) - std::fabs(s.shear)) * std::fabs(s.shear) / p.ks_area;
  return s;
}

/// Everything the interface holds, J/m: its normal part and its shear spring S²/(2k̄_sA).
inline double interface_energy(const BondForces& f, const BondProperties& p) {
  return interface_normal_energy(f.normal, f.moment, p) + 0.5 * f.shear * f.shear / p.ks_area;
}

/// What a bond in state s holds, J/m: an intact bond's strain energy, a broken interface's, else 0.
inline double held_energy(BondState s, const BondForces& f, const BondProperties& p) {
  if (s == BondState::Intact) return bond_strain_energy(f, p);
  if (s == BondState::Interface) return interface_energy(f, p);
  return 0.0;
}

}  // namespace drillsim::dem
