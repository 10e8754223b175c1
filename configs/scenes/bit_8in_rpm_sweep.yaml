# ROP and torque of the 8.5 in bit against bit speed at the quickstart's 80 kN and 30.3 MPa, and the
# bit's response surface over WOB x RPM (response_surface.h5, the form the drillstring reads), on the
# shipped DEM table (see bit_8in_carthage.yaml). The table's speeds span 1-3.5 m/s: the inner cutters
# are below it at every rpm and the gauge cutters above it past ~140 rpm, so the sweep runs with clamping
# (`drillsim info` on this scene says how far).
scene: bit
table: ../../tables/carthage_scratch_fine_side_flow.h5
layout: ../bits/pdc_8.5in_6blade.yaml
operating:
  wob: 80 kN
  rpm: {from: 20 rpm, to: 240 rpm, points: 23}
  bhp: 30.3 MPa
model:
  rings: default
  settle: true
  clamp: true               # speeds above the table's 1.5 m/s: the edge, counted and warned
response_surface:
  wob: {from: 0 kN, to: 200 kN, points: 40}
  rpm: {from: 0 rpm, to: 240 rpm, points: 25}
  bhp: 30.3 MPa
