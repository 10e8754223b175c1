# A laboratory drilling rig of the kind VARD was studied on: a short, stiff drive string, a VARD
# tool (a shaker with its own spring) and a small 35 mm PDC bit. Axial modes at hundreds of Hz.
name: lab rig, 2.3 m drive string, 35 mm bit
mud_density: 1000 kg/m3             # water
damping:
  axial_time_constant: 2e-5 s
  torsional_time_constant: 2e-5 s
  mud_axial_N_s_per_m2: 20
  mud_torsional_N_m_s_per_m: 0.01
sections:
  - {kind: collar, name: drive shaft, length: 2 m, od: 50 mm, id: 20 mm, elements: 16}
  - {kind: vard, name: VARD shaker and spring, length: 0.2 m, od: 60 mm, id: 20 mm,
     spring_stiffness: 5 MN/m, extra_mass: 3 kg}
  - {kind: collar, name: bit sub, length: 0.1 m, od: 40 mm, id: 10 mm, elements: 2}
  - {kind: bit, name: 35 mm PDC lab bit, length: 0.05 m, od: 35 mm, id: 5 mm, elements: 1, extra_mass: 0.3 kg}
