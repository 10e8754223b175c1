# Two 8.5 in PDC layouts drilled by the same 2500 m field string at the same operating point
# (80 kN, 120 rpm, the mud column's 30.3 MPa), with and without the 16 Hz VARD tool: ROP, MSE, torque, stick-slip,
# imbalance and the VARD gain side by side.
#   drillsim run configs/scenes/drill_layout_comparison.yaml       (about a minute)
# The first layout's runs are the scene's main run (results.h5, plots); the comparison is printed
# and written as layout_K_* keys in summary.json.
scene: drill
drillstring: ../drillstrings/field_2500m.yaml
bit:
  kind: bit_model
  layout: ../bits/pdc_8.5in_6blade.yaml
  compare_layouts: [../bits/pdc_8.5in_5blade_16mm.yaml]
  table: ../../tables/carthage_scratch_fine_side_flow.h5
  model: {rings: default, clamp: true, low_speed: clamp, load_share: equal, settle: false}
  share: as_loaded
vard: {frequency: 16 Hz, amplitude: 30 kN, ramp_time: 1 s}
compare_without_vard: true
operation:
  wob: 80 kN
  rpm: 120
  # bhp: from the well (1.2 g/cm3 mud over 2570 m): 30.3 MPa
  start: steady
  hook: {mode: hook_load}
  top_drive: {mode: stiff}
contact: {stiffness: 1 GN/m, damping: 200000 Ns/m}
solver: {preset: default}
time: {duration: 12 s, output_interval: 1 ms, steady_after: 4 s}
