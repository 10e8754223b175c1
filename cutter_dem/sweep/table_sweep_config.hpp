#pragma once
// Reads a `table` scene (docs/surrogate_table.md, "Making a table"):
//
//   scene: table
//   output: ../../tables/carthage_coarse.h5      # the table file (relative to the scene file)
//   cut:                                          # the base cut: the keys of a `cut` scene, inline or a file;
//     ...                                         # its loading's force, speed and pressure are replaced
//   grid:                                         # by each grid point's values
//     force: {from: 0.25 MN/m, to: 2 MN/m, points: 4, spacing: log}
//     speed: [1 m/s, 2 m/s, 4 m/s]
//     bhp: [0 MPa, 20 MPa]
//   # A table made from scratches (decision 102): the runs hold the cutter at each depth (the base
//   # cut's loading has only speed and pressure), grid.force is the table's force axis, and each
//   # (speed, pressure) column's depth and F_h at a thrust come from the scratches by monotone
//   # inversion (scratch_inversion.hpp):
//   #   depth: [1 mm, 2 mm, 3 mm]
//   realisations: 1                               # specimen seeds per grid point, or adaptive:
//   # realisations: {min: 2, max: 6, relative_tolerance: 0.1}   # add seeds until se/|mean| < 0.1
//   seed: 1                                       # base seed the realisations' seeds derive from
//   work_dir: optional folder for the finished runs (default: next to the table)
#include "core/config.hpp"
#include "core/grid_config.hpp"
#include "cutter_dem/sweep/table_sweep.hpp"

namespace drillsim::dem {

/// A scratch table's force-axis presets (`grid.force.points: coarse | default | fine`): 9, 33, 129 log
/// points; measured on the quickstart against 129, 9 points are 3–9 % off and 33 within 0.5 % (decisions
/// 112, 114). A table of force-controlled cuts takes a number (each point there is a DEM run).
inline GridPointPresets scratch_force_point_presets() { return {9, 33, 129}; }
TableSweepSetup read_table_sweep(const Config& root);
}  // namespace drillsim::dem
