# A five-blade 8.5 in bit with 16 mm cutters (fewer, larger cutters: 36 of them), from the generator.
name: pdc_8.5in_5blade_16mm
bit_diameter: 8.5 in
generate:
  blades: 5
  cutter_diameter: 16 mm
  cutter_count: 36
  back_rake: 20 deg
  blade_curvature_rad_per_m: 1.75
  exposure: 5 mm
