# The quickstart: Carthage limestone, the shipped DEM surrogate table made from frame-invariant
# scratches of 0.5-3 mm at 5-45 MPa, R_min 0.5 mm, the loose pile capped at the 3D side-flow height
# (tables/carthage_scratch_fine_side_flow.h5, decisions 103, 106, 115 and 116; what part of its work reads the table below its shallowest scratch, the report says),
# the 8.5 in six-blade PDC bit on the 2500 m field string, drilling at 80 kN and 120 rpm under
# the bottomhole pressure of its mud column (30.3 MPa), with an axial oscillation (VARD) tool at 16 Hz — and the same string
# again without it.
#   drillsim run configs/scenes/quickstart.yaml          (seconds on a 2-core machine)
# It prints a short report (ROP, MSE, torque, stability verdicts, the VARD gain) and draws its plots
# into out/quickstart/. No DEM runs here: the table serves, and it holds the recipe of its table
# scene, so it is reused (were it missing or made from other inputs, the table scene would remake
# it first: about 1.5 hours on 2 cores). See configs/scenes/drill_dem_check.yaml for the DEM check.
scene: drill
drillstring: ../drillstrings/field_2500m.yaml
bit:
  kind: bit_model
  layout: ../bits/pdc_8.5in_6blade.yaml
  table: ../../tables/carthage_scratch_fine_side_flow.h5
  table_scene: table_carthage_scratch_fine_side_flow.yaml
  # The same run on the two other shipped fine tables, made from the same scratches under the debris
  # rule's two bounds (decisions 107, 115-117), and on the same recipe with finer grains (R_min 0.35 mm,
  # its 30 MPa column only: read at 30 MPa, clamped and counted; decision 119), and on the same recipe on
  # the rock whose broken bonds keep their faces (the same UCS, E and nu, a stronger broken state; 30 MPa
  # column only; decision 124): the report prints how far each moves ROP and the gain.
  compare_tables:
    - {label: debris kept (2D pile), table: ../../tables/carthage_scratch_fine.h5}
    - {label: debris flushed, table: ../../tables/carthage_scratch_fine_flushed.h5}
    - {label: grains R_min 0.35 mm, table: ../../tables/carthage_scratch_fine_side_flow_r035.h5}
    - {label: broken bonds keep faces, table: ../../tables/carthage_scratch_fine_side_flow_faces.h5}
  model: {rings: default, clamp: true, low_speed: clamp, load_share: equal, settle: false}
  # rings: coarse/default/fine give the same ROP, MSE and gain within 0.02 % here (the ODE dominates the cost).
  # The report's intervals (the table's standard error, the interpolation difference and the other rule
  # below the scratches: 8 more drill runs, about 1 s): model.interval: none turns them off. The compared
  # tables above add 2 drill runs each and, with the intervals on, 8 more for each one's own interval
  # (decision 120; about 1.5 s per table on the 2-core box); compare_tables: [] turns them off.
  share: as_loaded
  rock: {ucs: 100 MPa, friction_angle: 30 deg}   # Carthage's laboratory UCS (the calibration's target); φ assumed
vard:
  frequency: 16 Hz
  amplitude: 30 kN
  ramp_time: 1 s
compare_without_vard: true
operation:
  wob: 80 kN
  rpm: 120
  # bhp: from the well (the string's 1.2 g/cm3 mud over its 2570 m): 30.3 MPa
  start: steady
  hook: {mode: hook_load}
  top_drive: {mode: stiff}
contact:
  stiffness: 1 GN/m
  damping: 200000 Ns/m
solver:
  preset: default   # coarse | default | fine, measured on this scene (docs/fidelity.md, 2-core shared box):
                    # coarse 0.27 s, 5x faster than fine (1.33 s), ROP and VARD gain -2.8 %, WOB amplitude +15 %;
                    # default 0.35 s, 4x faster, ROP and gain within 0.6 %, WOB amplitude within 1.9 % of fine
                    # (each with model.interval: none, both VARD runs; 2026-12-18, the 33-point table)
time:
  duration: 20 s
  output_interval: 1 ms
  steady_after: 5 s
