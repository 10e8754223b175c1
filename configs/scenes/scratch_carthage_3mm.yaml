# One scratch (a cut held at a depth of cut): Carthage limestone (R_min 1 mm), the 13 mm 20° cutter held 3 mm
# deep, 2 m/s, no bottomhole pressure, 150 x 30 mm, 40 ms (80 mm of cut). About 20-45 s on one thread.
# docs/cutting.md, "Scratch" and "Dissipation, debris and the scratch":
#   drillsim run configs/scenes/scratch_carthage_3mm.yaml --out out/scratch3
#   ... --set numerics.damping=dashpots --set material.contact.rolling_friction=0.3
# (for sweeps over the depth of cut: scene scratch, configs/scenes/scratch_carthage.yaml, docs/scratch.md)
scene: cut
fidelity: default    # coarse 0.04x the cost of fine, F_h +30 %, thrust +124 %; default 0.10x, +18 % / +70 %
                     # (R_min 1.4 / 1 / 0.5 mm; the 1.5 mm scratch at 30 MPa, docs/fidelity.md, "Grain size")
material: ../materials/carthage_limestone.yaml
specimen: {length: 150 mm, depth: 30 mm, radius_min: 1 mm}
cutter: ../cutters/pdc_13mm_20deg.yaml
loading: {control: depth, depth: 3 mm, speed: 2 m/s, pressure: 0 MPa}
stop: {duration: 0.04 s}
