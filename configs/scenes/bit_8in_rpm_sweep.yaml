# ROP and torque of the 8.5 in bit against bit speed at 60 kN and 20 MPa, and the bit's response
# surface over WOB x RPM (response_surface.h5, the form the drillstring reads).
# Table: the SYNTHETIC stand-in (see bit_8in_carthage.yaml).
scene: bit
table: ../../tables/synthetic_carthage.h5
layout: ../bits/pdc_8.5in_6blade.yaml
operating:
  wob: 60 kN
  rpm: {from: 20 rpm, to: 240 rpm, points: 23}
  bhp: 20 MPa
model:
  rings: default
  settle: true
response_surface:
  wob: {from: 0 kN, to: 200 kN, points: 40}
  rpm: {from: 0 rpm, to: 240 rpm, points: 25}
  bhp: 20 MPa
