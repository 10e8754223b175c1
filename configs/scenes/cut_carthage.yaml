# The reference cut: one 13 mm PDC cutter, 1 MN/m vertical force, 2 m/s, no bottomhole pressure,
# Carthage limestone (R_min 1 mm), 300 x 50 mm specimen, 0.125 s of cutting.
#   drillsim run configs/scenes/cut_carthage.yaml --out out/cut
scene: cut
fidelity: default            # coarse | default | fine (R_min 1.4 / 1 / 0.5 mm where specimen.radius_min is not
                             # given, specimen, duration, timestep safety); measured on the 1.5 mm scratch at 30 MPa
                             # (docs/fidelity.md, "Grain size"): coarse 0.04x the cost of fine, F_h +30 %, thrust
                             # +124 %; default 0.10x, F_h +18 %, thrust +70 % (the safety alone moves nothing)
material: ../materials/carthage_limestone.yaml
specimen:
  length: 300 mm
  depth: 50 mm
  radius_min: 1 mm
cutter: ../cutters/pdc_13mm_20deg.yaml
blade: {height: 30 mm}       # the blade the cutter sits in: its front continues the face to 30 mm (cuts deeper than the 13 mm face)
loading:
  force: 1 MN/m
  speed: 2 m/s
  pressure: 0 MPa
stop:
  duration: 0.125 s
output:
  snapshot_times: [0 s, 0.03 s, 0.0625 s, 0.125 s]
