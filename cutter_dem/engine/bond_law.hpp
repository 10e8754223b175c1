#pragma once
// The parallel bond (pure functions): Potyondy & Cundall (2004), IJRMMS 41:1329-1364, section 2.2,
// written for 2D disks of unit thickness t.
//
//   R̄ = λ̄ min(R_A, R_B),  A = 2 R̄ t,  I = (2/3) R̄³ t,  k̄_n = Ē_c/(R_A+R_B),  k̄_s = k̄_n/κ̄
//   ΔF̄_n = −k̄_n A v_n Δt   (F̄_n positive in compression; v_n > 0 when the pair opens)
//   ΔF̄_s =  k̄_s A v_t Δt   (shear force on i along t, as for the contact)
//   ΔM̄   =  k̄_n I (ω_j − ω_i) Δt   (moment on i; on j it is −M̄)
//   σ_max = −F̄_n/A + |M̄| R̄/I   (tension positive),   τ_max = |F̄_s|/A
//   breaks in tension when σ_max >= σ̄_c, else in shear when τ_max >= c̄ − σ̄ tan φ̄,
//   σ̄ = −F̄_n/A the mean normal stress (tension positive; φ̄ = 0 gives τ̄_c = c̄).
#include <cmath>
#include <cstdint>

namespace drillsim::dem {

/// Geometry, stiffness and strength of one bond (fixed when the bond is made).
struct BondProperties {
  double radius = 0.0;      // R̄, m
  double area = 0.0;        // A = 2 R̄ t, m² (t = 1 m)
  double inertia = 0.0;     // I = (2/3) R̄³ t, m⁴
  double kn_area = 0.0;     // k̄_n A, N/m
  double ks_area = 0.0;     // k̄_s A, N/m
  double kn_inertia = 0.0;  // k̄_n I, N m (per rad)
  double tensile_strength = 0.0;  // σ̄_c, Pa
  double cohesion = 0.0;          // c̄ (shear strength at zero normal stress), Pa
  double tan_friction_angle = 0.0; // tan φ̄
};

/// Forces carried by one bond.
struct BondForces {
  double normal = 0.0;  // F̄_n, compression positive, N/m
  double shear = 0.0;   // F̄_s on i along t, N/m
  double moment = 0.0;  // M̄ on i, N m/m
};

enum class BondFailure { None = 0, Tensile = 1, Shear = 2 };

/// A bond's state in the world: intact, broken in this step (until the step's end records the
/// crack), broken, or broken with its faces still carrying compression and friction
/// (bond_interface.hpp; only when the world's BondInterfaceModel is enabled). One byte per bond;
/// the byte values are part of the world's state hash.
enum class BondState : std::uint8_t { Broken = 0, Intact = 1, BrokeTensile = 2, BrokeShear = 3, Interface = 4 };
inline BondState broke_state(BondFailure f) {
  return f == BondFailure::Tensile ? BondState::BrokeTensile : BondState::BrokeShear;
}

/// Builds the properties from the two radii, the bond modulus Ē_c (Pa), κ̄ = k̄_n/k̄_s, λ̄ and strengths.
inline BondProperties make_bond_properties(double ra, double rb, double modulus, double stiffness_ratio,
                                           double radius_multiplier, double tensile_strength,
                                           double cohesion, double tan_friction_angle) {
  BondProperties p;
  p.radius = radius_multiplier * std::min(ra, rb);
  p.area = 2.0 * p.radius;
  p.inertia = (2.0 / 3.0) * p.radius * p.radius * p.radius;
  const double kn = modulus / (ra + rb);  // per unit area, Pa/m
  p.kn_area = kn * p.area;
  p.ks_area = kn / stiffness_ratio * p.area;
  p.kn_inertia = kn * p.inertia;
  p.tensile_strength = tensile_strength;
  p.cohesion = cohesion;
  p.tan_friction_angle = tan_friction_angle;
  return p;
}

/// One incremental update of the bond's forces from the relative motion over Δt.
inline BondForces update_bond(BondForces f, const BondProperties& p, double vn, double vt,
                              double omega_rel, double dt) {
  f.normal -= p.kn_area * vn * dt;
  f.shear += p.ks_area * vt * dt;
  f.moment += p.kn_inertia * omega_rel * dt;
  return f;
}

/// Dashpots in parallel with a bond (fraction β of critical on each of its stiffnesses, with the
/// pair's reduced mass m_r and reduced inertia I_r, as PFC's viscous damping of bonded contacts):
///   F̄_n^d = −2β sqrt(m_r k̄_nA) v_n,  F̄_s^d = 2β sqrt(m_r k̄_sA) v_t,  M̄^d = 2β sqrt(I_r k̄_nI) (ω_j − ω_i).
/// They act on relative motion only (a rigidly moving bonded body is not damped) and are not part
/// of the bond's state or of its failure check; `energy` is what they dissipate over Δt.
struct BondDashpot {
  BondForces forces;
  double energy = 0.0;
};
inline BondDashpot bond_dashpot(const BondProperties& p, double beta, double reduced_mass, double reduced_inertia,
                                double vn, double vt, double omega_rel, double dt) {
  const double cn = 2.0 * beta * std::sqrt(reduced_mass * p.kn_area);
  const double cs = 2.0 * beta * std::sqrt(reduced_mass * p.ks_area);
  const double cr = 2.0 * beta * std::sqrt(reduced_inertia * p.kn_inertia);
  BondDashpot d;
  d.forces = {-cn * vn, cs * vt, cr * omega_rel};
  d.energy = (cn * vn * vn + cs * vt * vt + cr * omega_rel * omega_rel) * dt;
  return d;
}

/// Largest tensile stress on the bond's edge, Pa (tension positive).
inline double bond_max_tensile_stress(const BondForces& f, const BondProperties& p) {
  return -f.normal / p.area + std::fabs(f.moment) * p.radius / p.inertia;
}

/// Largest shear stress on the bond, Pa.
inline double bond_max_shear_stress(const BondForces& f, const BondProperties& p) {
  return std::fabs(f.shear) / p.area;
}

/// The failure criterion: tensile first, then shear (Mohr-Coulomb with φ̄, cohesion c̄).
inline BondFailure bond_failure(const BondForces& f, const BondProperties& p) {
  if (bond_max_tensile_stress(f, p) >= p.tensile_strength) return BondFailure::Tensile;
  const double sigma = -f.normal / p.area;  // tension positive
  const double strength = p.cohesion - sigma * p.tan_friction_angle;
  if (bond_max_shear_stress(f, p) >= strength) return BondFailure::Shear;
  return BondFailure::None;
}

/// Strain energy held in a bond, J/m: F̄_n²/(2k̄_nA) + F̄_s²/(2k̄_sA) + M̄²/(2k̄_nI).
inline double bond_strain_energy(const BondForces& f, const BondProperties& p) {
  return 0.5 * f.normal * f.normal / p.kn_area + 0.5 * f.shear * f.shear / p.ks_area +
         0.5 * f.moment * f.moment / p.kn_inertia;
}

}  // namespace drillsim::dem
