# The default table's recipe (table_carthage_scratch_fine_side_flow.yaml: scratches of 0.5-3 mm, 1 and
# 3.5 m/s, two seeds, the loose pile capped at the 3D side-flow height) on a finer rock, R_min 0.35 mm,
# at the one BHP column the quickstart reads most (30 MPa; its 30.3 MPa is read there, clamped and
# counted): the grain-size check of the chain's headline figures (decision 119). The quickstart drills
# it as one of its compared tables (bit.compare_tables).
#   drillsim run configs/scenes/table_carthage_scratch_fine_side_flow_r035.yaml -> tables/carthage_scratch_fine_side_flow_r035.h5
# 16 scratches, 38 min on 2 threads (2026-12-18, the 2-core box). At 30 MPa against R_min 0.5 mm the
# thrust of the 1-3 mm scratches is 1-19 % lower and F_h 1-18 % lower; the quickstart's ROP without
# the tool +47 % (docs/fidelity.md, "Grain size").
scene: table
output: ../../tables/carthage_scratch_fine_side_flow_r035.h5
cut:
  fidelity: default
  material: ../materials/carthage_limestone.yaml
  cutter: ../cutters/pdc_13mm_20deg.yaml
  specimen: {length: 100 mm, depth: 24 mm, radius_min: 0.35 mm}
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
