# The default table's recipe (table_carthage_scratch_fine_side_flow.yaml: R_min 0.5 mm, scratches of
# 0.5-3 mm, 1 and 3.5 m/s, two seeds, the loose pile capped at the 3D side-flow height) on the rock whose
# debris resists rolling (configs/materials/carthage_limestone_rolling.yaml: contact.rolling_friction 0.3,
# the same intact rock), at the one BHP column the quickstart reads most (30 MPa; its 30.3 MPa is read
# there, clamped and counted): how far the chain's figures move with the debris' rolling resistance, which
# neither the calibration nor the 2D angle of repose can set (decision 124). The quickstart drills it as
# one of its compared tables (bit.compare_tables).
#   drillsim run configs/scenes/table_carthage_scratch_fine_side_flow_rolling.yaml -> tables/carthage_scratch_fine_side_flow_rolling.h5
scene: table
output: ../../tables/carthage_scratch_fine_side_flow_rolling.h5
cut:
  fidelity: default
  material: ../materials/carthage_limestone_rolling.yaml
  cutter: ../cutters/pdc_13mm_20deg.yaml
  specimen: {length: 100 mm, depth: 24 mm, radius_min: 0.5 mm}
  numerics: {damping: relative}
  loading: {speed: 2 m/s, pressure: 0 MPa, debris: side_flow}   # speed, pressure, depth from the grid
  stop: {duration: 0 s, cut_length: 40 mm}
  output: {snapshot_times: []}
grid:
  depth: [0.5 mm, 1 mm, 1.5 mm, 3 mm]
  force: {from: 0.02 MN/m, to: 1 MN/m, points: default, spacing: log}
  speed: [1 m/s, 3.5 m/s]
  bhp: [30 MPa]
realisations: 2
seed: 1
