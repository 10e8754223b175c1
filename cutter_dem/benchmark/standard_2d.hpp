#pragma once
// The standard unbonded 2D DEM problem (/work/shared/bench/dem_standard_2d/README.md, a copy of
// the packing in bench/data/settled_xyr.txt.gz): 20,000 settled disks, Hookean contact with
// shear history, normal viscous damping in LAMMPS' convention, three walls, gravity, fixed Δt.
// The same work LAMMPS' gran/hooke/history anchor does, so the two codes can be timed side by side.
#include <array>
#include <filesystem>
#include <vector>

#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem {

struct Disk { double x, y, r; };

/// Reads "x y r" lines (metres) from a text file, gzip-compressed or not.
std::vector<Disk> read_disks(const std::filesystem::path& file);

struct Standard2dParameters {
  double density = 2620.0;      // kg/m³
  double kn = 1e8;              // N/m
  double stiffness_ratio = 3.8; // kn/kt
  double friction = 0.5;
  double restitution = 0.5;     // of a pair of the smallest disks: sets γ_n
  double box_width = 0.3;       // m, walls at x = 0 and x = width, floor y = 0
  double gravity = 9.81;        // m/s²
  double timestep_factor = 0.2; // Δt = factor · sqrt(m_min/kn)
  double skin = 0.0;            // m; 0: the engine's default
};

/// The world of the standard problem, ready to step (all velocities zero).
World make_standard_2d_world(const std::vector<Disk>& disks, const Standard2dParameters& p);

}  // namespace drillsim::dem
