#pragma once
// Analytic bit laws after Detournay & Defourny (1992) and Detournay, Richard & Shepherd (2008),
// "Drilling response of drag bits: theory and experiment", IJRMMS 45:1347–1360.
//
// A PDC bit of radius a cutting a depth d per revolution with wear flats in full contact
// (regime II) takes
//     W = ζ ε a d + W_f,          T = ½ ε a² d + ½ μ γ a W_f,
// with ε the intrinsic specific energy of the rock (Pa), ζ the ratio of normal to tangential
// cutting force, μ the wear-flat friction coefficient, γ a bit-shape factor (≈ 1) and W_f the
// force carried by the wear flats. Below a threshold weight W_th the flats take everything
// (no cutting); above it W_f = W_th. So, for WOB = W:
//     d   = (W − W_th)₊ / (ζ ε a)                    [m/rev]
//     ROP = d Ω / (2π)                               [m/s]
//     TOB = ½ ε a² d + ½ μ γ a min(W, W_th)          [N m]
// The (·)₊ is smoothed over `threshold_smoothing` (N) so the ODE's right-hand side stays smooth.
// BHP raises the specific energy linearly, ε(BHP) = ε₀ + β BHP (chip hold-down; β = 0 turns it off).
//
// `VelocityWeakeningBit` multiplies the torque by 1 + κ exp(−Ω/Ω_w): at rest the bit needs
// (1 + κ) times the sliding torque to turn — the mechanism behind torsional stick-slip
// (Brett 1992, SPE Drilling Engineering 7:168–174; Richard, Germay & Detournay 2007).
#include "drillstring/bit_response.hpp"

namespace drillsim::drillstring {

struct DetournayBitParameters {
  double radius = 0.108;                // m (8.5 in bit)
  double specific_energy = 80e6;        // Pa, ε₀
  double specific_energy_per_bhp = 0.0; // β, dimensionless
  double cutting_force_ratio = 0.6;     // ζ
  double wear_flat_friction = 0.6;      // μ
  double bit_shape_factor = 1.0;        // γ
  double threshold_wob = 10e3;          // N, W_th
  double threshold_smoothing = 1e3;     // N
  // velocity weakening (only used by VelocityWeakeningBit)
  double weakening_excess = 0.0;        // κ: static / sliding torque − 1
  double weakening_speed = 1.0;         // rad/s, Ω_w
  void validate(const std::string& where) const;
};

class DetournayBit : public BitResponse {
 public:
  explicit DetournayBit(const DetournayBitParameters& p) : p_(p) {}
  double rop(double wob, double omega, double bhp) const override;
  double tob(double wob, double omega, double bhp) const override;
  std::string describe() const override;
  /// Depth of cut per revolution, m.
  double depth_per_rev(double wob, double bhp) const;
  const DetournayBitParameters& parameters() const { return p_; }

 protected:
  DetournayBitParameters p_;
};

class VelocityWeakeningBit : public DetournayBit {
 public:
  using DetournayBit::DetournayBit;
  double tob(double wob, double omega, double bhp) const override;
  std::string describe() const override;
};

/// A bit that takes a constant torque and drills at a constant rate whatever the WOB (above 0);
/// for tests that need a velocity-independent torque.
class ConstantTorqueBit : public BitResponse {
 public:
  ConstantTorqueBit(double torque, double rop_per_rev) : torque_(torque), rop_per_rev_(rop_per_rev) {}
  double rop(double wob, double omega, double bhp) const override;
  double tob(double wob, double omega, double bhp) const override;
  std::string describe() const override;

 private:
  double torque_, rop_per_rev_;
};

}  // namespace drillsim::drillstring
