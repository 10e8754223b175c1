# UCS test of the default material, Carthage limestone: 50 x 100 mm, R_min = 1.4 mm.
#   drillsim run configs/scenes/ucs_carthage.yaml
# Biaxial: --set loading.confining_stress="10 MPa". Finer grains: --set specimen.radius_min="1.0 mm".
# Past the peak (summary residual_axial_stress_Pa, the broken rock's strength that a cut at pressure works
# against): --set loading.post_peak_fraction=0.01 --set loading.max_axial_strain=0.1 (docs/dem_calibration.md).
scene: ucs
material: ../materials/carthage_limestone.yaml
fidelity: default          # coarse | default | fine: timestep safety 0.9/0.8/0.5, platen speed 0.1/0.05/0.025 m/s
                           # measured (docs/fidelity.md, "The UCS test"): coarse 0.16x the loop of fine, default
                           # 0.32x, both within 0.5 % of fine on UCS, E and nu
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
