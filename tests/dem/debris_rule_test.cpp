// The debris rules (cutter_dem/cutting/debris_rule.hpp): which loose grains each rule removes.
#include <gtest/gtest.h>

#include <cmath>

#include "cutter_dem/cutting/debris_rule.hpp"

namespace drillsim::dem::cutting {
namespace {

// Five grains of radius 1 mm around a tip at (0, 0) with a 13 mm face and the original surface at 5 mm.
struct Scene {
  Particles p;
  std::vector<int> intact;
  DebrisFrame at{{0.0, 0.0}, 0.013, 0.005};
  Scene() {
    const double r = 1e-3;
    auto add = [&](double x, double y, int bonds) {
      p.add(static_cast<ParticleId>(p.size()), x, y, r, 2600.0);
      intact.push_back(bonds);
    };
    add(0.010, 0.0070, 0);   // 0: loose, wholly above the surface, ahead, below the face top
    add(0.010, 0.0150, 0);   // 1: loose, ahead, wholly above the face top
    add(-0.020, 0.0150, 0);  // 2: loose, behind the tip, above the face top
    add(0.010, 0.0055, 0);   // 3: loose, straddling the surface (bottom at 4.5 mm)
    add(0.010, 0.0150, 2);   // 4: bonded, above everything
  }
};

TEST(DebrisRule, KeepRemovesNothing) {
  const Scene s;
  EXPECT_TRUE(debris_to_remove(DebrisRule::keep, s.p, s.intact, s.at).empty());
}

TEST(DebrisRule, AboveSurfaceRemovesLooseGrainsWhollyAboveTheOriginalSurfaceAnywhere) {
  const Scene s;
  EXPECT_EQ(debris_to_remove(DebrisRule::above_surface, s.p, s.intact, s.at), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(DebrisRule, JunkSlotRemovesOnlyLooseGrainsAheadOfTheTipAboveTheFace) {
  const Scene s;
  EXPECT_EQ(debris_to_remove(DebrisRule::junk_slot, s.p, s.intact, s.at), (std::vector<std::size_t>{1}));
}

// The cap of a heap standing across the cutter's width at the cuttings' angle of repose: h_s = (D/2)·tan φ_c.
TEST(DebrisRule, SideFlowCapIsHalfTheCutterWidthTimesTheTangentOfTheReposeAngle) {
  EXPECT_NEAR(SideFlow{}.cap_height(), 0.0065 * std::tan(35.0 * M_PI / 180.0), 1e-12);  // 4.55 mm for 13 mm, 35°
  EXPECT_NEAR((SideFlow{0.016, 40.0 * M_PI / 180.0}).cap_height(), 6.713e-3, 1e-6);
}

TEST(DebrisRule, SideFlowKeepsTheHeapUpToItsCapAndRemovesWhatStandsWhollyAboveIt) {
  Scene s;
  s.at.side_flow_height = SideFlow{}.cap_height();  // cap at 5 + 4.55 mm: grain 0 (bottom 6 mm) stays
  EXPECT_EQ(debris_to_remove(DebrisRule::side_flow, s.p, s.intact, s.at), (std::vector<std::size_t>{1, 2}));
  s.at.side_flow_height = 0.0;  // no heap at all: the same as above_surface
  EXPECT_EQ(debris_to_remove(DebrisRule::side_flow, s.p, s.intact, s.at),
            debris_to_remove(DebrisRule::above_surface, s.p, s.intact, s.at));
  s.at.side_flow_height = 0.02;  // a cap above every grain: nothing goes, as keep
  EXPECT_TRUE(debris_to_remove(DebrisRule::side_flow, s.p, s.intact, s.at).empty());
}

TEST(DebrisRule, NamesRoundTripAndAnUnknownNameIsRefused) {
  for (DebrisRule r : {DebrisRule::keep, DebrisRule::junk_slot, DebrisRule::above_surface, DebrisRule::side_flow})
    EXPECT_EQ(debris_rule_from(debris_rule_name(r)), r);
  EXPECT_THROW(debris_rule_from("flush"), std::invalid_argument);
}

}  // namespace
}  // namespace drillsim::dem::cutting
