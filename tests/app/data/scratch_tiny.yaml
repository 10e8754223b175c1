# A tiny scratch sweep for the tests: 2 depths on R_min 1 mm grains, cuts of 1.6 cutter lengths
# (21 mm) on specimens of about 60 x 20 mm: a few seconds each.
scene: scratch
cut:
  fidelity: default
  material: ../../../configs/materials/carthage_limestone.yaml
  cutter: ../../../configs/cutters/pdc_13mm_20deg.yaml
  specimen: {radius_min: 1 mm}
  loading: {speed: 2 m/s, pressure: 0 MPa}
depths: [2 mm, 4 mm]
sizing: {depth_min: 20 mm, depth_factor: 4, entry_lengths: 0.4, steady_lengths: 1.2}
