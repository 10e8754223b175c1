# Carthage limestone (carthage_limestone.yaml, the default material) with rolling resistance on its
# unbonded contacts (contact.rolling_friction 0.3; docs/dem.md, "Contact"): the same intact rock, whose
# debris resists rolling as angular fragments do. The debris' angle of repose cannot calibrate it in 2D
# (12.4 deg at 0, 17 deg at 0.3, crushed rock 35-40 deg: docs/cutting.md, "Debris: the angle of repose"),
# and at 30 MPa the resolved scratch doubles with it (118 -> 258 MPa, two packings) while the biaxial
# test's post-peak stress rises by a fifth (docs/cutting.md, "The resolved cut works against the broken
# rock's strength"). Not a calibration: it exists to measure how far the chain's figures move with the
# debris' rolling resistance (decision 124). Every other value as in the default material.
name: carthage_limestone_rolling
bulk_density: 2620 kg/m3
contact:
  modulus: 83 GPa
  stiffness_ratio: 3.8
  friction: 0.5
  rolling_friction: 0.3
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
