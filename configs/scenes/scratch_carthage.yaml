# A scratch sweep of Carthage limestone: the 13 mm 20 deg PDC cutter held at depths of cut from
# 0.1 to 10 mm (9 log-spaced), 2 m/s, no bottomhole pressure (docs/scratch.md).
#   drillsim run configs/scenes/scratch_carthage.yaml --out out/scratch
# Fidelity: the default preset, R_min 1 mm for every depth (R_max 1.66 mm). Depths below about one
# grain radius (here d < ~1 mm: the first four depths) are below the model's resolution: the cutter
# then scrapes single grains and their ε is not the rock's (F_h hardly changes with d there, so ε
# grows as 1/d); they are run and written to show where that is, but left out of the analysis
# (analysis.min_depth: 1 mm, R_min).
# A finer grain (fidelity: fine, R_min 0.5 mm) costs about 8 times as much (4x the grains, half the
# timestep). Each case's specimen and cut are sized to its depth (sizing below, docs/scratch.md).
scene: scratch
cut:
  fidelity: default          # R_min 1 mm, timestep safety 0.8
  material: ../materials/carthage_limestone.yaml
  cutter: ../cutters/pdc_13mm_20deg.yaml
  loading:
    speed: 2 m/s
    pressure: 0 MPa
depths: {min: 0.1 mm, max: 10 mm, count: 9}
sizing:
  depth_min: 0 m             # 0: 20 R_max (33 mm); the specimen depth is max(depth_min, depth_factor d)
  depth_factor: 6
  entry_lengths: 1           # cut length = (entry + steady) max(d, cutter length 13 mm) = 78 mm
  steady_lengths: 5
analysis:
  tolerance: 0.25            # plateau and transition rule (cutter_dem/scratch/scratch_analysis.hpp)
  min_depth: 1 mm            # = R_min: shallower depths are below the grains' resolution (not analysed)
