# Side-by-side ranking of layouts at the same operating point (ROP, MSE, ring ROP spread,
# imbalance), with WOB curves for each, on the shipped DEM table at the quickstart's point (80 kN,
# 120 rpm, 30.3 MPa; see bit_8in_carthage.yaml).
scene: bit
table: ../../tables/carthage_scratch_fine_side_flow.h5
layouts:
  - ../bits/pdc_8.5in_6blade.yaml
  - ../bits/pdc_8.5in_generated.yaml
  - ../bits/pdc_8.5in_5blade_16mm.yaml
operating:
  wob: [80 kN, 40 kN, 60 kN, 100 kN, 120 kN, 160 kN]
  rpm: 120 rpm
  bhp: 30.3 MPa
model:
  rings: default
  settle: true
  # The settled share loads some cutters far above the as-loaded share; on the table made from
  # scratches, whose depth is held above its deepest scratch, it reaches the table's top force at
  # 160 kN: clamp (counted and warned) instead of stopping.
  clamp: true
