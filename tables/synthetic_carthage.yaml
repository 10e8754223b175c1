# SYNTHETIC surrogate table standing in for Carthage limestone until the DEM makes real tables
# (a later sweep ships tables/carthage_coarse.h5). Not DEM results: every value follows the stated
# cutter law exactly (core/synthetic_table.hpp), written in the real table format:
#   d = F / (zeta * eps),   h = eps * d,   eps = (eps0 + k_P * BHP) * (V / V_ref)^beta
# with eps0 = 120 MPa (intrinsic specific energy), zeta = 0.6, k_P = 1.5, beta = 0.03, and a 3 %
# spread in the *_std fields so that readers and plots have something to show.
# Remake it with:  ./build/drillsim run tables/synthetic_carthage.yaml
scene: synthetic_table
name: synthetic_carthage (linear cutter law, NOT DEM)
output: synthetic_carthage.h5
law:
  intrinsic_specific_energy: 120 MPa
  zeta: 0.6
  bhp_coefficient: 1.5
  speed_exponent: 0.03
  reference_speed: 1 m/s
  force_exponent: 1
  relative_spread: 0.03
axes:
  force: {from: 20 kN/m, to: 3 MN/m, points: 16, spacing: log}
  speed: {from: 0.05 m/s, to: 5 m/s, points: 9, spacing: log}
  bhp: [0 MPa, 5 MPa, 10 MPa, 20 MPa, 30 MPa, 50 MPa]
