// Why a force-controlled cut did not cut (cut_figures.hpp, cut_did_not_cut): the three reasons it
// gives are each told apart, and a cut that cut gives none. A specimen whose bonds all broke before
// the cut (a material too weak to stand, one of the design's DEM extremes) is not "elastic
// indentation": the cutter sinks into a cohesionless bed, and the warning says that.
#include <gtest/gtest.h>

#include "cutter_dem/cutting/cut_figures.hpp"

namespace drillsim::dem::cutting {
namespace {

CutFigures cut_that_cut() {
  CutFigures f;
  f.mean_cut_depth_m = 3e-3;
  f.final_cut_depth_m = 3e-3;
  f.cracks_tensile = 40;
  f.bonds_at_start = 200;
  return f;
}

TEST(CutDidNotCut, ACutThatBrokeBondsAtDepthGivesNoReason) { EXPECT_EQ(cut_did_not_cut(cut_that_cut()), ""); }

TEST(CutDidNotCut, ACutterAboveTheSurfaceRodeOnTheRock) {
  CutFigures f = cut_that_cut();
  f.mean_cut_depth_m = -1e-4;
  EXPECT_NE(cut_did_not_cut(f).find("stayed on or above"), std::string::npos);
}

TEST(CutDidNotCut, NoBondBrokenAtDepthIsElasticIndentation) {
  CutFigures f = cut_that_cut();
  f.cracks_tensile = 0;
  EXPECT_NE(cut_did_not_cut(f).find("elastic indentation"), std::string::npos);
}

TEST(CutDidNotCut, NoIntactBondAtTheStartIsACohesionlessBedNotIndentation) {
  CutFigures f = cut_that_cut();
  f.cracks_tensile = 0;
  f.bonds_at_start = 0;
  const std::string why = cut_did_not_cut(f);
  EXPECT_NE(why.find("no intact bond"), std::string::npos) << why;
  EXPECT_NE(why.find("cohesionless"), std::string::npos) << why;
  EXPECT_EQ(why.find("elastic indentation"), std::string::npos) << why;
}

}  // namespace
}  // namespace drillsim::dem::cutting
