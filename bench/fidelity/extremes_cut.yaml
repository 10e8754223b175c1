# The small cut the DEM extremes of bench/fidelity/extremes.py start from (issue #15 item 5): coarse grains on a
# 70 x 25 mm specimen, 0.3 MN/m at 2 m/s, BHP 0, 6 ms (12 mm of travel) — seconds per run. Each case changes one
# key with --set; the case list says which outcome it must have.
scene: cut
fidelity: coarse
material: ../../configs/materials/carthage_limestone.yaml
specimen: {length: 70 mm, depth: 25 mm, radius_min: 1.4 mm}
cutter: ../../configs/cutters/pdc_13mm_20deg.yaml
loading: {force: 0.3 MN/m, speed: 2 m/s, pressure: 0 MPa}
stop: {duration: 0.006 s}
