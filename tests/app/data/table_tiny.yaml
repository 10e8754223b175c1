# A tiny table for the tests: 2 x 1 x 2 coarse cuts on an 80 x 20 mm specimen, a few seconds each.
scene: table
output: tiny_table.h5
cut:
  fidelity: coarse
  material: ../../../configs/materials/carthage_limestone.yaml
  cutter: ../../../configs/cutters/pdc_13mm_20deg.yaml
  specimen: {length: 80 mm, depth: 20 mm, radius_min: 1.4 mm}
  loading: {force: 0.3 MN/m, speed: 2 m/s}
  stop: {duration: 0 s, cut_length: 15 mm}
grid:
  force: [0.2 MN/m, 0.4 MN/m]
  speed: [2 m/s]
  bhp: [0 MPa, 10 MPa]
realisations: 1
seed: 3
