# The same 8.5 in six-blade bit sketched from a few parameters by the layout generator:
# 48 cutters of 13 mm spaced evenly in radius and dealt to the blades in turn (spiral order).
name: pdc_8.5in_generated
bit_diameter: 8.5 in
generate:
  blades: 6
  cutter_diameter: 13 mm
  cutter_count: 48
  back_rake: 20 deg
  side_rake: 0 deg
  blade_curvature_rad_per_m: 1.75
  exposure: 4 mm
