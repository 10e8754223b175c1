#pragma once
// Synthetic surrogate tables: the real table format filled from a stated cutter law instead of the
// DEM, for tests, examples and the bit model's closed-form checks, until DEM tables exist.
//
// The law is the cutting part of Detournay & Defourny's (1992) single-cutter model for a sharp
// cutter: the cutting force per unit width is proportional to the cut area,
//     horizontal force  h = ε d,        vertical force  F = ζ ε d,
// so  d = F / (ζ ε)  and  h = F / ζ,  with ε the intrinsic specific energy (Pa) and ζ the ratio of
// vertical to horizontal force. Optional departures (each off by default, so the default law is
// exactly linear in F):
//     ε(V, P) = (ε0 + k_P · P) · (V / V_ref)^β       BHP raises the specific energy (k_P ≥ 0),
//                                                     a weak speed effect (β)
//     d = F_ref / (ζ ε) · (F / F_ref)^n               a non-linear force response (n ≠ 1)
// and h = ε d in every case. The spread fields are `relative_spread` times the value.
#include <cstddef>
#include <string>
#include <vector>

#include "core/surrogate_table.hpp"

namespace drillsim {

struct SyntheticCutterLaw {
  double intrinsic_specific_energy_Pa = 100e6;  // ε0 (Pa), at BHP 0 and V = V_ref
  double force_ratio_zeta = 0.6;                // ζ = vertical / horizontal force (-)
  double bhp_coefficient = 0.0;                 // k_P (-): ε grows by k_P per Pa of BHP
  double speed_exponent = 0.0;                  // β (-)
  double reference_speed_m_per_s = 1.0;         // V_ref (m/s)
  double force_exponent = 1.0;                  // n (-)
  double reference_force_N_per_m = 1e6;         // F_ref (N/m), only used when n ≠ 1
  double relative_spread = 0.0;                 // std fields = this × value (-)

  /// ε(V, P) (Pa).
  double specific_energy(double speed_m_per_s, double bhp_Pa) const;
  /// Mean cut depth d(F, V, P) (m).
  double cut_depth(double force_N_per_m, double speed_m_per_s, double bhp_Pa) const;
  /// Mean horizontal force per unit width h = ε d (N/m).
  double horizontal_force(double force_N_per_m, double speed_m_per_s, double bhp_Pa) const;
  /// The law and its parameters as YAML text (stored as the table's recipe).
  std::string recipe_yaml() const;
  /// Checks the parameters; throws InputError naming the bad one.
  void validate() const;
};

struct SyntheticTableSpec {
  SyntheticCutterLaw law;
  std::vector<TableAxis> axes;         // must include force and speed; bhp and others optional
  std::vector<std::size_t> failed_cases;  // flat indices to record as failed (for tests of readers)
  std::string name = "synthetic";      // a label stored in the recipe
};

/// A complete table from the law: every case done except `failed_cases`. Axes other than force,
/// speed and BHP do not change the values (the law is quasi-static).
SurrogateTable make_synthetic_table(const SyntheticTableSpec& spec);

}  // namespace drillsim
