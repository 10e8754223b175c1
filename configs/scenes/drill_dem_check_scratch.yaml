# The quickstart's drill run with the DEM check on the default scratch table (issue #15, the coupling
# row of docs/fidelity.md): three cutters' last 60 ms of the run — their force f_i(t) = s_i WOB(t) and
# speed V_i(t) = r_i Ω(t) under the VARD tool — are sent to the DEM as scratches held to the depth the
# table gives along the profile, d_i(t) = C̄(f_i(t), V_i(t), BHP), with the table's own recipe (R_min
# 0.5 mm, relative damping, debris side_flow); the summary compares the DEM's mean thrust with the mean force the string
# applied (`dem_check_cutterN_thrust_dem_minus_applied_fraction`) and its F_h with the table's along the
# profile (`..._horizontal_force_dem_minus_quasi_static_fraction`). Cutter 20 (r 51 mm, 0.65 m/s) runs
# below the table's lowest speed, so its row also measures that clamp; 34 (r 79 mm, 1.0 m/s) sits on the
# table's speed; 42 (r 101 mm, 1.27 m/s) is the gauge. About 10 min on 2 threads (specimen made once).
#   drillsim run configs/scenes/drill_dem_check_scratch.yaml --threads 2
scene: drill
drillstring: ../drillstrings/field_2500m.yaml
bit:
  kind: bit_model
  layout: ../bits/pdc_8.5in_6blade.yaml
  table: ../../tables/carthage_scratch_fine_side_flow.h5
  model: {rings: default, clamp: true, low_speed: clamp, load_share: equal, settle: false, interval: none}
  share: as_loaded
  rock: {ucs: 100 MPa, friction_angle: 30 deg}
vard: {frequency: 16 Hz, amplitude: 30 kN, ramp_time: 1 s}
compare_without_vard: false
operation:
  wob: 80 kN
  rpm: 120
  start: steady
  hook: {mode: hook_load}
  top_drive: {mode: stiff}
contact: {stiffness: 1 GN/m, damping: 200000 Ns/m}
time: {duration: 8 s, output_interval: 0.5 ms, steady_after: 3 s}
dem_check:
  cutters: [20, 34, 42]
  window: 0.06 s
  cut:                                            # the default table's scratch (table_carthage_scratch_fine_side_flow.yaml)
    fidelity: default
    material: ../materials/carthage_limestone.yaml
    cutter: ../cutters/pdc_13mm_20deg.yaml
    specimen: {length: 125 mm, depth: 24 mm, radius_min: 0.5 mm}   # 20 mm start + 77 mm of travel + the cutter
    numerics: {damping: relative}
    loading: {control: depth, depth: 1 mm, speed: 1 m/s, debris: side_flow}   # depth, speed: each cutter's profile
    stop: {duration: 0.06 s}
    output: {snapshot_times: []}
