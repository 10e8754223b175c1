# The fine Carthage scratch table (table_carthage_scratch_fine.yaml: R_min 0.5 mm, 0.5-3 mm, 1 and
# 3.5 m/s, 5-45 MPa, two seeds) with the loose debris capped at the 3D side-flow height: grains with no
# intact bond left that lie wholly above h_s = (D/2) tan(phi_c) = 4.55 mm over the original surface are
# removed (loading.debris: side_flow, a 13 mm cutter, cuttings at 35 deg; checked every 1000 steps). In
# 3D the heap a cutter pushes spills past the cutter's sides and stops growing; in 2D it cannot, and kept
# it grows with the length of cut (3 mm, 30 MPa, R_min 1 mm: F_h 500 kN/m over the first 40 mm, 636 over
# 320 mm), flushed it is gone (412). Capped, it is steady from the first 40 mm (575 there, 567 over
# 320 mm: docs/fidelity.md, "Simulated time"; decision 115), so this table's 40 mm scratches stand
# for a long cut.
#   drillsim run configs/scenes/table_carthage_scratch_fine_side_flow.yaml -> tables/carthage_scratch_fine_side_flow.h5
# Everything else as in table_carthage_scratch_fine.yaml (specimen 100 x 24 mm, 40 mm of cut).
scene: table
output: ../../tables/carthage_scratch_fine_side_flow.h5
cut:
  fidelity: default
  material: ../materials/carthage_limestone.yaml
  cutter: ../cutters/pdc_13mm_20deg.yaml
  specimen: {length: 100 mm, depth: 24 mm, radius_min: 0.5 mm}
  numerics: {damping: relative}
  loading: {speed: 2 m/s, pressure: 0 MPa, debris: side_flow}   # speed, pressure, depth from the grid; side_flow: {cutter_width: 13 mm, repose_angle: 35 deg} by default
  stop: {duration: 0 s, cut_length: 40 mm}
  output: {snapshot_times: []}
grid:
  depth: [0.5 mm, 1 mm, 1.5 mm, 3 mm]                 # the scratches
  force: {from: 0.02 MN/m, to: 1 MN/m, points: default, spacing: log}  # the thrust axis: coarse 9, default 33, fine 129 log points
                                      # (no DEM run; on the quickstart on this table 9 are 2–7 % and 33 0.4–3 % from 129: decisions 112, 114)
  speed: [1 m/s, 3.5 m/s]
  bhp: [5 MPa, 15 MPa, 30 MPa, 45 MPa]
realisations: 2
seed: 1
