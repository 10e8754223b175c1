# Side-by-side ranking of layouts at the same operating point (ROP, MSE, ring ROP spread,
# imbalance), with WOB curves for each. Table: the SYNTHETIC stand-in (see bit_8in_carthage.yaml).
scene: bit
table: ../../tables/synthetic_carthage.h5
layouts:
  - ../bits/pdc_8.5in_6blade.yaml
  - ../bits/pdc_8.5in_generated.yaml
  - ../bits/pdc_8.5in_5blade_16mm.yaml
operating:
  wob: [60 kN, 20 kN, 40 kN, 80 kN, 100 kN, 120 kN]
  rpm: 120 rpm
  bhp: 20 MPa
model:
  rings: default
  settle: true
