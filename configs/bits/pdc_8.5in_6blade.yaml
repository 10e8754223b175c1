# A realistic 8.5 in (215.9 mm) six-blade PDC bit with 42 cutters of 13 mm.
# Cone (r < 30 mm): the three primary blades (1, 3, 5) carry the positions in turn, 4.4 mm apart in
# radius; from the nose to the gauge all six blades carry them in turn ("spiral" placement), about
# 2.00 mm apart, so every swept annulus overlaps its neighbours (covering overlap, several passes
# per ring). Blades curve back 0.1 deg per mm of radius. The gauge cutter's annulus ends at the bit
# radius. Closest cutter centres on the face: 12.0 mm.
name: pdc_8.5in_6blade
bit_diameter: 8.5 in
defaults: {diameter: 13 mm, back_rake: 20 deg, side_rake: 0 deg, exposure: 4 mm}
cutters:
  - {radius: 5.00 mm, angle: 0.50 deg, blade: 1}
  - {radius: 9.40 mm, angle: 120.94 deg, blade: 3}
  - {radius: 13.80 mm, angle: 241.38 deg, blade: 5}
  - {radius: 18.20 mm, angle: 1.82 deg, blade: 1}
  - {radius: 22.60 mm, angle: 122.26 deg, blade: 3}
  - {radius: 27.00 mm, angle: 242.70 deg, blade: 5}
  - {radius: 31.40 mm, angle: 3.14 deg, blade: 1}
  - {radius: 33.40 mm, angle: 63.34 deg, blade: 2}
  - {radius: 35.40 mm, angle: 123.54 deg, blade: 3}
  - {radius: 37.40 mm, angle: 183.74 deg, blade: 4}
  - {radius: 39.41 mm, angle: 243.94 deg, blade: 5}
  - {radius: 41.41 mm, angle: 304.14 deg, blade: 6}
  - {radius: 43.41 mm, angle: 4.34 deg, blade: 1}
  - {radius: 45.41 mm, angle: 64.54 deg, blade: 2}
  - {radius: 47.41 mm, angle: 124.74 deg, blade: 3}
  - {radius: 49.41 mm, angle: 184.94 deg, blade: 4}
  - {radius: 51.41 mm, angle: 245.14 deg, blade: 5}
  - {radius: 53.42 mm, angle: 305.34 deg, blade: 6}
  - {radius: 55.42 mm, angle: 5.54 deg, blade: 1}
  - {radius: 57.42 mm, angle: 65.74 deg, blade: 2}
  - {radius: 59.42 mm, angle: 125.94 deg, blade: 3}
  - {radius: 61.42 mm, angle: 186.14 deg, blade: 4}
  - {radius: 63.42 mm, angle: 246.34 deg, blade: 5}
  - {radius: 65.42 mm, angle: 306.54 deg, blade: 6}
  - {radius: 67.43 mm, angle: 6.74 deg, blade: 1}
  - {radius: 69.43 mm, angle: 66.94 deg, blade: 2}
  - {radius: 71.43 mm, angle: 127.14 deg, blade: 3}
  - {radius: 73.43 mm, angle: 187.34 deg, blade: 4}
  - {radius: 75.43 mm, angle: 247.54 deg, blade: 5}
  - {radius: 77.43 mm, angle: 307.74 deg, blade: 6}
  - {radius: 79.43 mm, angle: 7.94 deg, blade: 1}
  - {radius: 81.44 mm, angle: 68.14 deg, blade: 2}
  - {radius: 83.44 mm, angle: 128.34 deg, blade: 3}
  - {radius: 85.44 mm, angle: 188.54 deg, blade: 4}
  - {radius: 87.44 mm, angle: 248.74 deg, blade: 5}
  - {radius: 89.44 mm, angle: 308.94 deg, blade: 6}
  - {radius: 91.44 mm, angle: 9.14 deg, blade: 1}
  - {radius: 93.44 mm, angle: 69.34 deg, blade: 2}
  - {radius: 95.45 mm, angle: 129.54 deg, blade: 3}
  - {radius: 97.45 mm, angle: 189.74 deg, blade: 4}
  - {radius: 99.45 mm, angle: 249.94 deg, blade: 5}
  - {radius: 101.45 mm, angle: 310.14 deg, blade: 6}
