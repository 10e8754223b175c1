# The Carthage table made from scratches at half the grain size (R_min 0.5 mm) and down to 0.5 mm
# depth of cut: the same cutter, material, damping, speeds and pressures as
# table_carthage_scratch.yaml (R_min 1 mm, 1.5-6 mm), so that the two tables compare grain sizes
# at 1.5 and 3 mm, and so that a bit whose cutters carry 0.1-0.3 MN/m at field pressure reads
# measured scratches instead of the rule below the shallowest one (docs/surrogate_table.md, "The
# fine table"; decision 106).
#   drillsim run configs/scenes/table_carthage_scratch_fine.yaml   -> tables/carthage_scratch_fine.h5
# The specimen is 100 x 24 mm (8x the deepest cut): at R_min 0.5 mm, 1 mm deep, 30 MPa, 1 m/s a 100 x 20 mm
# one gave the 150 x 30 mm specimen's F_h and thrust within their standard errors at 0.4x the cost, and
# at R_min 1 mm a specimen 6.7x the cut deep is as good as a deeper one (docs/fidelity.md, "Specimen depth
# and length"). 40 mm of cut per scratch (the R_min 1 mm table cuts 80 mm; both are short of the ~80 mm a
# scratch at 30 MPa needs to build its steady F_h: docs/fidelity.md, "Simulated time"). The 0.5 mm
# scratch is one R_min deep: below the 1.5 R_min the coarse table keeps; it is the grain-scale end of
# this table, kept because the field bits' lightest cutters are there, and said so in the docs.
# Not below 5 MPa (as the coarse table): the frame-invariant cut leaves the rock at 0-1 MPa.
scene: table
output: ../../tables/carthage_scratch_fine.h5
cut:
  fidelity: default
  material: ../materials/carthage_limestone.yaml
  cutter: ../cutters/pdc_13mm_20deg.yaml
  specimen: {length: 100 mm, depth: 24 mm, radius_min: 0.5 mm}
  numerics: {damping: relative}
  loading: {speed: 2 m/s, pressure: 0 MPa}     # each run's speed, pressure and depth from the grid
  stop: {duration: 0 s, cut_length: 40 mm}
  output: {snapshot_times: []}
grid:
  depth: [0.5 mm, 1 mm, 1.5 mm, 3 mm]                 # the scratches
  force: {from: 0.02 MN/m, to: 1 MN/m, points: default, spacing: log}  # the thrust axis: coarse 9, default 33, fine 129 log points
                                      # (no DEM run; on the quickstart 9 are 3–9 % and 33 within 0.5 % of 129: decisions 112, 114)
  speed: [1 m/s, 3.5 m/s]
  bhp: [5 MPa, 15 MPa, 30 MPa, 45 MPa]
realisations: 2
seed: 1
