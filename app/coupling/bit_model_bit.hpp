#pragma once
// The bit model as the drillstring's bit (the design's chain: table -> bit_model -> drillstring).
//
//   bit:
//     kind: bit_model
//     layout: ../bits/pdc_8.5in_6blade.yaml
//     table: ../../tables/carthage_coarse.h5      # or tables: [...], as in a `bit` scene
//     model: {rings: default, clamp: true, low_speed: clamp, load_share: equal}
//     share: as_loaded                            # how WOB(t) is shared among the cutters: as_loaded | settled
//     surface: {wob: {from: 0 kN, to: 200 kN, points: 41}, rpm: {from: 10 rpm, to: 300 rpm, points: 30}}
//
// The bit model is evaluated once on the WOB × speed grid at the scene's BHP (a response surface);
// the drillstring reads that surface, and the cutters' shares s_i = F_i / W at the mean WOB give the
// per-cutter force profiles F_i(t) = s_i WOB(t) (drillstring.md, "Per-cutter force profiles").
#include <memory>
#include <string>
#include <vector>

#include "bit_model/bit_model.hpp"
#include "core/config.hpp"
#include "drillstring/drill_setup.hpp"
#include "drillstring/response_surface_bit.hpp"

namespace drillsim::app {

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
};

/// True when the scene's `bit:` map asks for the bit model.
bool wants_bit_model(const Config& bit);

/// Reads and builds the bit-model bit for the drill `setup` (its BHP and WOB set the share).
BitModelBit make_bit_model_bit(const Config& bit, const drillstring::DrillSetup& setup, double nominal_wob,
                               double nominal_rpm, double bhp);

}  // namespace drillsim::app
