# Five-cutter laboratory bit, 55 mm, deliberately not symmetric from the top: the cutters sit at
# irregular angles, and the inner one crosses the axis (the model splits it into two half-cutters).
name: lab_5cutter_55mm
bit_diameter: 55 mm
defaults: {diameter: 13 mm, back_rake: 20 deg, side_rake: 0 deg, exposure: 4 mm}
cutters:
  - {name: c1, radius: 4.0 mm, angle: 0 deg, blade: 1}
  - {name: c2, radius: 9.5 mm, angle: 137 deg, blade: 2}
  - {name: c3, radius: 14.0 mm, angle: 251 deg, blade: 3}
  - {name: c4, radius: 18.0 mm, angle: 65 deg, blade: 4}
  - {name: c5, radius: 21.0 mm, angle: 305 deg, blade: 5}
