# ROP-vs-WOB and MSE-vs-WOB curves of the 8.5 in bit at 120 rpm and two bottomhole pressures,
# with the settled share at every point, on the shipped DEM table (see bit_8in_carthage.yaml).
# `drillsim info` on this scene: the settled share loads the gauge cutters up to ~4 MN/m at 200 kN,
# far above the table's 1 MN/m, and 0 MPa is below its 5 MPa, so the sweep runs with clamping (counted and
# warned per point range).
scene: bit
table: ../../tables/carthage_scratch_fine_side_flow.h5
layout: ../bits/pdc_8.5in_6blade.yaml
operating:
  wob: {from: 5 kN, to: 200 kN, points: 40}
  rpm: 120 rpm
  bhp: [0 MPa, 20 MPa]
model:
  rings: default
  settle: true
  clamp: true               # the settled share above the table's top force: the edge, counted and warned
