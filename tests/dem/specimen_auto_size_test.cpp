// `specimen.size: auto` (cut_config_auto_size.hpp; issue #15 item 4): the specimen's depth and
// length are the stated multiples of the expected depth of cut — the held depth of a scratch, or
// F / (ζ σ̄_c) under force control — with their minimums and room for the cut's travel; a table's
// base cut is sized for the grid's largest force; bad multiples and contradicting keys are refused
// naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/config.hpp"
#include "core/error.hpp"
#include "cutter_dem/cutting/cut_config.hpp"
#include "cutter_dem/cutting/cut_config_auto_size.hpp"
#include "cutter_dem/sweep/table_sweep_config.hpp"

using namespace drillsim;
using namespace drillsim::dem;

namespace {

const std::string kSrc = DRILLSIM_SOURCE_DIR;

std::string cut_text(const std::string& specimen, const std::string& loading, const std::string& stop) {
  return "material: " + kSrc + "/configs/materials/carthage_limestone.yaml\ncutter: " + kSrc +
         "/configs/cutters/pdc_13mm_20deg.yaml\nfidelity: coarse\nspecimen: " + specimen + "\nloading: " + loading +
         "\nstop: " + stop + "\n";
}

cutting::CutSetup read(const std::string& text) { return cutting::read_cut_setup(Config::parse(text, "auto.yaml")); }

double mm_up(double x) { return std::ceil(x * 1e3 - 1e-9) * 1e-3; }

std::string message_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SpecimenAutoSize, AForceCutIsSizedFromForceOverDragRatioTimesBondStrength) {
  // 1 MN/m on the default limestone (σ̄_c 91 MPa): d_e = 1e6 / (0.5 · 91e6) = 22.0 mm.
  const auto s = read(cut_text("{size: auto, radius_min: 1 mm}", "{force: 1 MN/m, speed: 2 m/s}",
                               "{duration: 0 s, cut_length: 40 mm}"));
  const double d_e = 1e6 / (0.5 * 91e6);
  EXPECT_NEAR(cutting::expected_cut_depth(s, 1e6), 0.02198, 1e-5);
  EXPECT_NEAR(s.specimen.depth, mm_up(3 * d_e), 1e-12);    // 66 mm
  EXPECT_NEAR(s.specimen.length, mm_up(10 * d_e), 1e-12);  // 220 mm: ten cut depths, more than the travel needs
  EXPECT_NEAR(s.specimen.depth, 0.066, 1e-12);
  EXPECT_NEAR(s.specimen.length, 0.220, 1e-12);
  EXPECT_NO_THROW(s.validate());
}

TEST(SpecimenAutoSize, AScratchIsSevenDepthsDeepByDefaultAForceCutThree) {
  // A scratch's d_e is its depth exactly, and at 30 MPa 5 d lost the thrust while 6.7 d agreed with 20 d
  // (docs/fidelity.md, "Specimen depth"): 7 d = 21 mm for a 3 mm scratch, above the 8.3 mm minimum of 0.5 mm
  // grains. A force cut keeps 3 d_e (its d_e errs deep; the test above).
  const auto s = read(cut_text("{size: auto, radius_min: 0.5 mm}", "{control: depth, depth: 3 mm, speed: 2 m/s}",
                               "{duration: 0 s, cut_length: 40 mm}"));
  EXPECT_NEAR(s.specimen.depth, 0.021, 1e-12);
  EXPECT_EQ(cutting::kAutoDepthMultipleScratch, 7.0);
  EXPECT_EQ(cutting::kAutoDepthMultipleForce, 3.0);
  EXPECT_NO_THROW(s.validate());
}

TEST(SpecimenAutoSize, StatedMultiplesAndTheTravelOfTheCutSetTheSize) {
  // A scratch at 3 mm, depth 4 d = 12 mm (above the 10 R_max = 8.3 mm minimum of 0.5 mm grains);
  // the 150 mm of travel need more than 5 d: start offset + the cutter's reach + travel + 6 R_max.
  const auto s = read(cut_text("{size: auto, radius_min: 0.5 mm, depth_multiple: 4, length_multiple: 5}",
                               "{control: depth, depth: 3 mm, speed: 2 m/s}", "{duration: 0 s, cut_length: 150 mm}"));
  EXPECT_NEAR(s.specimen.depth, 0.012, 1e-12);
  const double r_max = 0.5e-3 * s.material.radius_ratio;
  EXPECT_NEAR(s.specimen.length, mm_up(s.start_offset + cutting::cutter_front_reach(s.cutter) + 0.150 + 6 * r_max),
              1e-12);
  EXPECT_GT(s.specimen.length, 0.150 + s.start_offset);
  EXPECT_NO_THROW(s.validate());
}

TEST(SpecimenAutoSize, TheMinimumsHoldForAShallowCut) {
  // 0.05 MN/m: d_e 1.1 mm, 3 d_e = 3.3 mm is below the 10 R_max = 23 mm of coarse grains; stated
  // minimums win over the multiples likewise.
  const auto s = read(cut_text("{size: auto}", "{force: 0.05 MN/m, speed: 2 m/s}", "{duration: 0 s, cut_length: 15 mm}"));
  const double r_max = s.material.radius_min * s.material.radius_ratio;
  EXPECT_NEAR(s.specimen.depth, mm_up(10 * r_max), 1e-12);
  EXPECT_NEAR(s.specimen.length, mm_up(40 * r_max), 1e-12);
  const auto t = read(cut_text("{size: auto, min_depth: 30 mm, min_length: 120 mm}", "{force: 0.05 MN/m, speed: 2 m/s}",
                               "{duration: 0 s, cut_length: 15 mm}"));
  EXPECT_NEAR(t.specimen.depth, 0.030, 1e-12);
  EXPECT_NEAR(t.specimen.length, 0.120, 1e-12);
}

TEST(SpecimenAutoSize, BadMultiplesAndContradictingKeysAreRefusedNamingTheKey) {
  const std::string ld = "{force: 1 MN/m, speed: 2 m/s}", st = "{duration: 0 s, cut_length: 40 mm}";
  EXPECT_NE(message_of(cut_text("{size: auto, depth_multiple: 1}", ld, st)).find("depth_multiple"), std::string::npos);
  EXPECT_NE(message_of(cut_text("{size: auto, length_multiple: 0.5}", ld, st)).find("length_multiple"), std::string::npos);
  EXPECT_NE(message_of(cut_text("{size: auto, depth_multiple: -3}", ld, st)).find("depth_multiple"), std::string::npos);
  EXPECT_NE(message_of(cut_text("{size: auto, length: 300 mm}", ld, st)).find("length"), std::string::npos);
  EXPECT_NE(message_of(cut_text("{size: automatic}", ld, st)).find("size"), std::string::npos);
  EXPECT_NE(message_of(cut_text("{length: 300 mm, depth: 50 mm, depth_multiple: 3}", ld, st)).find("depth_multiple"),
            std::string::npos);
  EXPECT_EQ(message_of(cut_text("{size: auto, depth_multiple: 4}", ld, st)), "");
}

TEST(SpecimenAutoSize, ATableBaseCutIsSizedForTheLargestForceOfItsGrid) {
  const std::string text = "output: t.h5\ncut:\n" + [] {
    std::string c = cut_text("{size: auto, radius_min: 1.4 mm}", "{force: 0.3 MN/m, speed: 2 m/s}",
                             "{duration: 0 s, cut_length: 15 mm}");
    std::string indented;
    for (std::size_t i = 0, j; i < c.size(); i = j + 1) {
      j = c.find('\n', i);
      indented += "  " + c.substr(i, j - i) + "\n";
    }
    return indented;
  }() + "grid:\n  force: [0.2 MN/m, 1.2 MN/m]\n  speed: [2 m/s]\nrealisations: 1\n";
  const TableSweepSetup s = read_table_sweep(Config::parse(text, "table.yaml"));
  EXPECT_NEAR(s.base.specimen.depth, mm_up(3 * 1.2e6 / (0.5 * 91e6)), 1e-12);  // 80 mm, not the base's 0.3 MN/m
}
