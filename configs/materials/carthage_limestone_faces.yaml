# Carthage limestone (carthage_limestone.yaml, the default material) with broken bonds that keep their
# faces (bond.after_break: interface; docs/dem.md, "A broken bond's faces"): the same intact rock (UCS,
# E, nu within the packings' scatter: 117.6 against 110.1 MPa at R_min 0.5 mm) whose broken state stays
# interlocked — at 30 MPa confinement the biaxial test carries 112 MPa at 6-10 % strain against the
# default's 72 (docs/dem_calibration.md, "Biaxial test"). Every other value as in the default material.
# Not a calibration: its post-peak is not tuned to data (decision 124); it exists to measure how far the
# chain's figures move with the broken rock's strength (docs/cutting.md, "The resolved cut works against
# the broken rock's strength").
name: carthage_limestone_faces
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
  after_break: interface
grains:
  radius_min: 1.4 mm
  radius_ratio: 1.66
  distribution: uniform
seed: 1
