# The two laboratory bits (two-cutter 36 mm, five-cutter 55 mm) over a WOB range at 60 rpm and
# atmospheric pressure. Table: the SYNTHETIC stand-in (see bit_8in_carthage.yaml).
scene: bit
table: ../../tables/synthetic_carthage.h5
layouts:
  - ../bits/lab_2cutter_36mm.yaml
  - ../bits/lab_5cutter_55mm.yaml
operating:
  wob: {from: 0.5 kN, to: 8 kN, points: 16}
  rpm: 60 rpm
  bhp: 0 MPa
model:
  rings: default
  settle: true
