#pragma once
// The bit model as the drillstring's bit (the design's chain: table -> bit_model -> drillstring).
//
//   bit:
//     kind: bit_model
//     layout: ../bits/pdc_8.5in_6blade.yaml
//     compare_layouts: [../bits/pdc_8.5in_5blade_16mm.yaml]   # optional: more layouts, same string
//     compare_tables:                             # optional: the same run on tables made under other
//       - {label: debris kept, table: ../../tables/carthage_scratch_fine.h5}   # stated choices
//     table: ../../tables/carthage_coarse.h5      # or tables: [...], as in a `bit` scene
//     table_scene: table_carthage.yaml            # optional: the table scene that makes `table`;
//                                                 # then a missing table (or one of another recipe)
//                                                 # is made before the drill runs
//     model: {rings: default, clamp: true, low_speed: clamp, load_share: equal}
//     share: as_loaded                            # how WOB(t) is shared among the cutters: as_loaded | settled
//     surface: {wob: {from: 0 kN, to: 200 kN, points: 41}, rpm: {from: 10 rpm, to: 300 rpm, points: 30}}
//
// The bit model is evaluated once on the WOB × speed grid at the scene's BHP (a response surface);
// the drillstring reads that surface, and the cutters' shares s_i = F_i / W at the mean WOB give the
// per-cutter force profiles F_i(t) = s_i WOB(t) (drillstring.md, "Per-cutter force profiles").
//
// Reading (`read_bit_model_bit`, at the edge, before any work) and building (`build_bit_model_bit`,
// which reads the tables and evaluates the surface) are separate, so a scene can make a missing
// table first and build the bit after it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/coupling/table_maker.hpp"
#include "bit_model/bit_model.hpp"
#include "bit_model/bit_model_config.hpp"
#include "bit_model/response_surface.hpp"
#include "core/config.hpp"
#include "drillstring/response_surface_bit.hpp"

namespace drillsim::app {

/// Everything the scene says about its bit-model bit, tables not yet read.
struct BitModelBitSpec {
  bit::ModelSettings settings;
  std::vector<bit::TableRef> tables;
  bit::BitLayout layout;
  std::vector<bit::BitLayout> compare_layouts;  // `compare_layouts`: more layouts drilled by the same string
  std::vector<bit::ComparedTable> compare_tables;  // `compare_tables`: more tables drilled by the same string
  bool settled_share = false;
  bit::ResponseGridSpec grid;                   // the response surface's WOB × rpm grid at the BHP
  double nominal_wob = 0, nominal_rpm = 0, bhp = 0;  // N, rev/min, Pa: the share is taken here
  std::optional<TablePlan> table_plan;          // the sweep that makes tables[0], when `table_scene` is given
  std::string table_scene_file;
  bit::RockStrength rock;                       // `bit.rock`: for MSE against the rock's strength
  // The tables moved by these many standard errors (depth, horizontal force) when built: a corner
  // of the seed spread's interval (bit_model/figure_interval.hpp); 0 for the table as it is.
  double depth_shift_k = 0, force_shift_k = 0;
  // The tables made from scratches read under the other rule below their scratches (an interval's corner).
  bool other_scratch_rule = false;

  /// True when the table must be made (it is missing or holds another recipe) before `build`.
  bool needs_table() const { return table_plan && !table_plan->table_is_current(); }
};

struct BitModelBit {
  std::unique_ptr<bit::BitModel> model;
  std::unique_ptr<drillstring::ResponseSurfaceBit> response;
  bool settled_share = false;
  std::vector<double> shares;      // s_i at the nominal WOB (sum 1)
  std::vector<double> widths;      // swept width w_i of each cutter, m
  std::vector<double> radii;       // radial position r_i of each cutter, m
  std::string table_file, table_recipe_hash;
  double surface_build_seconds = 0;
  std::size_t surface_points = 0;
  bit::TableQueryCounts surface_counts;  // the response surface's table look-ups, by axis and side
};

/// True when the scene's `bit:` map asks for the bit model.
bool wants_bit_model(const Config& bit);

/// Reads the bit-model bit. The table files are checked now unless the table scene will make them.
BitModelBitSpec read_bit_model_bit(const Config& bit, double nominal_wob, double nominal_rpm, double bhp);

/// Reads the tables and builds the bit model, its response surface and the cutters' shares.
BitModelBit build_bit_model_bit(const BitModelBitSpec& spec);

}  // namespace drillsim::app
