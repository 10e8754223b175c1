# The 8.5 in six-blade PDC bit at one operating point on the shipped DEM table of Carthage limestone,
# at the quickstart's point (80 kN, 120 rpm, the 30.3 MPa of its mud column): the same question, the
# same table, so the same answer as the quickstart's steady bit (decision 74).
#   drillsim info configs/scenes/bit_8in_carthage.yaml   the force, speed and BHP ranges it asks of the
#                                                       table, and whether the table covers them
# A bit scene that names no table reads this one (decision 73). The SYNTHETIC table (a stated linear
# cutter law, tables/synthetic_carthage.yaml) is for tests and for users who state a law:
#   --set table=tables/synthetic_carthage.h5   (every output then says SYNTHETIC in its first line)
scene: bit
table: ../../tables/carthage_scratch_fine_side_flow.h5   # the default: the DEM table from scratches, R_min 0.5 mm, debris side_flow (0.02-1 MN/m, 1-3.5 m/s, 5-45 MPa)
# The same point on the two other fine tables from the same scratches, made under the debris rule's
# bounds (decisions 107, 115-117), on the same recipe with finer grains (R_min 0.35 mm, 30 MPa only;
# decision 119) and on the rock whose broken bonds keep their faces (30 MPa only; decision 124): the
# report prints how far each moves the figures.
compare_tables:
  - {label: debris kept (2D pile), table: ../../tables/carthage_scratch_fine.h5}
  - {label: debris flushed, table: ../../tables/carthage_scratch_fine_flushed.h5}
  - {label: grains R_min 0.35 mm, table: ../../tables/carthage_scratch_fine_side_flow_r035.h5}
  - {label: broken bonds keep faces, table: ../../tables/carthage_scratch_fine_side_flow_faces.h5}
layout: ../bits/pdc_8.5in_6blade.yaml
operating:
  wob: 80 kN
  rpm: 120 rpm
  bhp: 30.3 MPa             # the quickstart's mud column (1.2 g/cm3 over 2570 m)
model:
  rings: default            # coarse (50) | default (150) | fine (600) | a number
                            # measured (docs/fidelity.md, "Rings", the fine table, 80 kN, 30.3 MPa): as loaded,
                            # every preset within 0.01 % of fine; settled, coarse is 80 % high and default 11.5 %
                            # high (2.5 ms per point against fine's 9 ms): use fine for a settled figure.
  interpolation: multilinear  # or monotone_cubic: on the fine table ROP within 0.5 %, settled 2.8 %; the
                              # intervals carry this difference (interval: {spread_k, interpolation})
  clamp: true               # the settled share loads the gauge cutter to 2.5 MN/m at 80 kN on the fine table,
                            # above its 1 MN/m: clamped, counted and warned (false: an error naming the cutter)
  low_speed: clamp          # near-axis rings below the table's lowest speed use that speed (counted)
  load_share: equal
  settle: true
rock:                       # for MSE against the rock's strength (without it: n/a)
  ucs: 100 MPa              # Carthage's laboratory UCS (the DEM calibration's target)
  friction_angle: 30 deg    # assumed, for the confined strength at the BHP
