# The standard unbonded 2D DEM problem (bench/data/README.md; /work/shared/bench/dem_standard_2d/):
# 20,000 settled disks, Hookean contact with shear history, LAMMPS-style normal damping, walls,
# gravity, dt = 0.2 sqrt(m_min/kn) = 9.0725e-7 s, 10,000 steps. Writes particle_steps_per_second.
#   drillsim run configs/scenes/bench_standard_2d.yaml --threads 1
scene: dem_benchmark
packing: ../../bench/data/settled_xyr.txt.gz
steps: 10000
contact:
  density: 2620 kg/m3
  normal_stiffness: 1e8 N/m
  stiffness_ratio: 3.8
  friction: 0.5
  restitution: 0.5
box_width: 0.3 m
gravity: 9.81 m/s2
timestep_factor: 0.2
