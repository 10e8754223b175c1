# ROP-vs-WOB and MSE-vs-WOB curves of the 8.5 in bit at 120 rpm and two bottomhole pressures,
# with the settled share at every point. Table: the SYNTHETIC stand-in (see bit_8in_carthage.yaml).
scene: bit
table: ../../tables/synthetic_carthage.h5
layout: ../bits/pdc_8.5in_6blade.yaml
operating:
  wob: {from: 5 kN, to: 200 kN, points: 40}
  rpm: 120 rpm
  bhp: [0 MPa, 20 MPa]
model:
  rings: default
  settle: true
