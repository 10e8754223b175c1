# calibrated by drillsim `scene: calibrate` (moduli, strengths and stiffness ratios scaled)
name: carthage_limestone_calibrated
bulk_density: 2620 kg/m3
contact:
  modulus: 75.5652 GPa
  stiffness_ratio: 2.34413
  friction: 0.5
bond:
  modulus: 75.5652 GPa
  stiffness_ratio: 2.34413
  radius_multiplier: 1
  tensile_strength_mean: 132.382 MPa
  tensile_strength_sd: 29.0951 MPa
  shear_strength_mean: 132.382 MPa
  shear_strength_sd: 29.0951 MPa
  friction_angle: 0 deg
grains:
  radius_min: 1.4 mm
  radius_ratio: 1.66
  distribution: uniform
seed: 1
