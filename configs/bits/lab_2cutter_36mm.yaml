# Two-cutter laboratory bit, 36 mm: two 13 mm cutters on opposite sides, their swept annuli
# [0, 13] mm and [5, 18] mm overlap over 5–13 mm, so the face is covered with no core left.
name: lab_2cutter_36mm
bit_diameter: 36 mm
defaults: {diameter: 13 mm, back_rake: 20 deg, side_rake: 0 deg, exposure: 4 mm}
cutters:
  - {name: inner, radius: 6.5 mm, angle: 0 deg, blade: 1}
  - {name: outer, radius: 11.5 mm, angle: 180 deg, blade: 2}
