# A field string: about 2300 m of 5 in drill pipe, heavy-weight pipe, 150 m of 6.75 in collars,
# an axial oscillation (VARD) tool with its shock-sub spring 6 m above an 8.5 in PDC bit.
# Element counts give ~25 m pipe elements (13 per wavelength at 16 Hz: ~1 % dispersion).
name: field 2570 m, 5 in DP, 6.75 in collars, 8.5 in bit
mud_density: 1.2 g/cm3
steel: {young_modulus: 210 GPa, shear_modulus: 80.8 GPa, density: 7850 kg/m3}
damping:
  axial_time_constant: 2e-4 s       # Kelvin-Voigt: c = tau EA/L per element (zeta = omega tau / 2)
  torsional_time_constant: 2e-4 s
  mud_axial_N_s_per_m2: 10          # N s/m per metre of string
  mud_torsional_N_m_s_per_m: 0.02   # N m s/rad per metre of string
sections:
  - {kind: drill_pipe, name: 5 in drill pipe 19.5 lb/ft, length: 2300 m, od: 5 in, id: 4.276 in, elements: 92}
  - {kind: heavy_weight, name: 5 in HWDP, length: 110 m, od: 5 in, id: 3 in, elements: 11}
  - {kind: collar, name: 6.75 in drill collars, length: 150 m, od: 6.75 in, id: 2.8125 in, elements: 15}
  - {kind: vard, name: axial oscillation tool + shock sub, length: 4 m, od: 6.75 in, id: 2.5 in,
     spring_stiffness: 20 MN/m, extra_mass: 100 kg}
  - {kind: collar, name: 8 in near-bit collar, length: 6 m, od: 8 in, id: 2.8125 in, elements: 2}
  - {kind: bit, name: 8.5 in PDC bit, length: 0.4 m, od: 8.5 in, id: 2 in, elements: 1, extra_mass: 30 kg}
