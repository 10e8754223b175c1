# The fine Carthage scratch table (table_carthage_scratch_fine.yaml: R_min 0.5 mm, 0.5-3 mm, 1 and
# 3.5 m/s, 5-45 MPa, two seeds) with the loose debris flushed: every grain with no intact bond left
# that lies wholly above the original surface is removed (loading.debris: above_surface, checked every
# 1000 steps), as the mud flushes the cuttings from a real cutter's groove. In 2D the cut rock cannot
# flow past the cutter's sides, so without this a pile of loose grains grows ahead of the cutter and
# the scratch's F_h grows with the length of cut (3 mm, 30 MPa, R_min 1 mm: about 500 kN/m over the
# first 80 mm, 675 kN/m after; 410 kN/m and steady with the debris flushed; docs/fidelity.md,
# "Simulated time"; decision 107).
#   drillsim run configs/scenes/table_carthage_scratch_fine_flushed.yaml  -> tables/carthage_scratch_fine_flushed.h5
# Everything else as in table_carthage_scratch_fine.yaml (specimen 100 x 24 mm, 40 mm of cut).
scene: table
output: ../../tables/carthage_scratch_fine_flushed.h5
cut:
  fidelity: default
  material: ../materials/carthage_limestone.yaml
  cutter: ../cutters/pdc_13mm_20deg.yaml
  specimen: {length: 100 mm, depth: 24 mm, radius_min: 0.5 mm}
  numerics: {damping: relative}
  loading: {speed: 2 m/s, pressure: 0 MPa, debris: above_surface}   # speed, pressure, depth from the grid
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
