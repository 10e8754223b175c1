# Carthage limestone, the default material (design: cutter_dem.md, "Default material").
# Contact stiffness 83 GN/m per metre of thickness is read as E_c = 83 GPa; k_n/k_s = 3.8 (21.8 GN/m).
# Laboratory: E = 76 GPa, nu = 0.29, UCS = 100 MPa. See docs/dem_calibration.md for what this gives.
name: carthage_limestone
bulk_density: 2620 kg/m3
contact:
  modulus: 83 GPa
  stiffness_ratio: 3.8
  friction: 0.5
bond:
  modulus: 83 GPa
  stiffness_ratio: 3.8
  radius_multiplier: 1.0
  tensile_strength_mean: 91 MPa
  tensile_strength_sd: 20 MPa
  shear_strength_mean: 91 MPa
  shear_strength_sd: 20 MPa
  friction_angle: 0 deg
grains:
  radius_min: 1.4 mm
  radius_ratio: 1.66
  distribution: uniform
seed: 1
