# UCS test of Carthage limestone with the micro-parameters calibrated at R_min = 1.4 mm
# (configs/scenes/calibrate_carthage.yaml; docs/dem_calibration.md): 50 x 100 mm.
#   drillsim run configs/scenes/ucs_carthage_calibrated.yaml
# Biaxial: --set loading.confining_stress="10 MPa". Finer grains: --set specimen.radius_min="1.0 mm".
scene: ucs
material: ../materials/carthage_limestone_calibrated.yaml
fidelity: default          # coarse | default | fine: timestep safety 0.9/0.8/0.5, platen speed 0.1/0.05/0.025 m/s
specimen:
  width: 50 mm
  height: 100 mm
  radius_min: 1.4 mm
  isotropic_stress: 1 MPa  # installed at genesis, about 1% of the expected UCS
loading:
  confining_stress: 0 MPa  # > 0: biaxial test with servo side walls
  local_damping: 0.7
  platen_stiffness_factor: 10
  platen_friction: 0
  post_peak_fraction: 0.6
