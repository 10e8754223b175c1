# The shipped Carthage table made from scratches (decision 102; docs/surrogate_table.md, "A table
# made from scratches"): the default 13 mm / 20° PDC cutter held at 1.5, 3 and 6 mm in Carthage
# limestone (the design's material, R_min 1 mm, the default fidelity) at 1 and 3.5 m/s and 5 to 45 MPa
# of bottomhole pressure, under the frame-invariant relative damping (numerics.damping: relative:
# the dissipation acts on each grain's motion relative to its neighbours, not on the cut's own
# steady motion; docs/cutting.md, "A little pressure holds the chips"), two specimen seeds. Each
# (speed, pressure) column's depth and F_h at a thrust come from its scratches by monotone
# inversion; a thrust above the deepest scratch's is a missing point that says so.
#   drillsim run configs/scenes/table_carthage_scratch.yaml   -> tables/carthage_scratch.h5
# Not below 5 MPa: at 0–1 MPa the frame-invariant cut leaves the rock most of the time (the chips
# fly off; docs/cutting.md), so no row is made there and a bit at a lower BHP reads this table's
# 5 MPa row, counted and warned as a clamp.
scene: table
output: ../../tables/carthage_scratch.h5
cut:
  fidelity: default
  material: ../materials/carthage_limestone.yaml
  cutter: ../cutters/pdc_13mm_20deg.yaml
  specimen: {length: 150 mm, depth: 40 mm, radius_min: 1 mm}
  numerics: {damping: relative}
  loading: {speed: 2 m/s, pressure: 0 MPa}     # each run's speed, pressure and depth from the grid
  stop: {duration: 0 s, cut_length: 80 mm}
  output: {snapshot_times: []}
grid:
  depth: [1.5 mm, 3 mm, 6 mm]                         # the scratches (>= 1.5 R_min: resolved by the grains)
  force: {from: 0.02 MN/m, to: 1 MN/m, points: default, spacing: log}  # the thrust axis: 33 log points (decisions 112, 114; 9 until 2026-12-18)
  speed: [1 m/s, 3.5 m/s]                           # the quickstart's cutters reach 3.4 m/s
  bhp: [5 MPa, 15 MPa, 30 MPa, 45 MPa]
realisations: 2
seed: 1
