# The shipped surrogate table for Carthage limestone and the default 13 mm / 20° PDC cutter,
# coarse fidelity (R_min 1.4 mm, 150 x 40 mm specimen, 40 mm of cut per case, one seed).
#   drillsim run configs/scenes/table_carthage.yaml            -> tables/carthage_coarse.h5
#   mpirun -n 4 drillsim run configs/scenes/table_carthage.yaml   (the same table, on 4 processes)
# A finer table: --set cut.fidelity=default --set output=tables/carthage_default.h5 (see
# docs/surrogate_table.md for its cost).
scene: table
output: ../../tables/carthage_coarse.h5
cut:
  fidelity: coarse
  material: ../materials/carthage_limestone.yaml
  cutter: ../cutters/pdc_13mm_20deg.yaml
  specimen: {length: 150 mm, depth: 40 mm, radius_min: 1.4 mm}
  loading: {force: 0.2 MN/m, speed: 2 m/s}     # replaced by each grid point
  stop: {duration: 0 s, cut_length: 40 mm}
  output: {snapshot_times: []}
grid:
  force: {from: 0.05 MN/m, to: 0.8 MN/m, points: 5, spacing: log}
  speed: [0.5 m/s, 1 m/s, 2 m/s, 4 m/s]
  bhp: [0 MPa, 10 MPa, 20 MPa, 40 MPa]
realisations: 1
seed: 1
