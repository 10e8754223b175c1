# Torsional stick-slip of the field string: a bit whose torque falls with speed (velocity
# weakening), turned at 60 rpm by a speed-controlled top drive with inertia; no VARD tool.
# drillsim run configs/scenes/drill_field_stick_slip.yaml
scene: drill
drillstring: ../drillstrings/field_2500m.yaml
bit:
  kind: velocity_weakening
  specific_energy: 200 MPa
  cutting_force_ratio: 0.8
  wear_flat_friction: 0.6
  threshold_wob: 20 kN
  static_torque_excess: 1.0          # the bit needs twice its sliding torque to start turning
  weakening_speed: 5 rad/s
operation:
  wob: 80 kN
  rpm: 60
  start: rest
  hook: {mode: hook_load}
  top_drive: {mode: pi_motor, inertia: 500 kgm2, gain_p: 2000 Nms/rad, gain_i_N_m_per_rad: 500, ramp_time: 2 s}
solver:
  preset: default
time:
  duration: 60 s
  output_interval: 5 ms
  steady_after: 20 s
