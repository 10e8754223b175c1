// Bit bounce: a VARD force twice the static WOB lifts the bit off bottom in every tool cycle (a
// light bit on a stiff contact may land and leave again within one cycle: chatter). Root finding
// places each lift-off and landing where the penetration crosses zero (WOB = 0 there), lift-offs
// and landings alternate, and the time off bottom is a fraction of the run.
#include <gtest/gtest.h>

#include "drill_test_support.hpp"
#include "drillstring/drill_figures.hpp"
#include "drillstring/drill_simulation.hpp"

using namespace drill_test;

TEST(BitBounce, LargeVardForceBouncesEveryCycleAndEventsAreFound) {
  LoadedScene s = load_scene("drill_lab_vard.yaml", {"vard.amplitude=3 kN", "vard.frequency=50 Hz", "time.duration=0.5",
                                                     "time.steady_after=0.2", "solver.rtol=1e-6"});
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  const DrillResult r = simulate(model);
  const DrillFigures f = drill_figures(model, r);
  const double cycles = 50.0 * (0.5 - 0.2);
  EXPECT_GE(static_cast<double>(f.bounce_count), cycles);
  std::vector<int> per_cycle(static_cast<int>(cycles), 0);
  for (const DrillEvent& e : r.events)
    if (e.kind == DrillEvent::Kind::LiftOff && e.time >= 0.2) {
      const int k = static_cast<int>((e.time - 0.2) * 50.0);
      if (k < static_cast<int>(cycles)) ++per_cycle[k];
    }
  for (std::size_t k = 0; k < per_cycle.size(); ++k) EXPECT_GE(per_cycle[k], 1) << "no lift-off in cycle " << k;
  EXPECT_GT(f.time_off_bottom, 0.05 * 0.3);
  EXPECT_LT(f.time_off_bottom, 0.95 * 0.3);
  // events alternate lift-off / landing and sit on the zero of the penetration (WOB = 0 there)
  DrillEvent::Kind last = DrillEvent::Kind::Landing;
  int contact_events = 0;
  for (const DrillEvent& e : r.events) {
    if (e.kind != DrillEvent::Kind::LiftOff && e.kind != DrillEvent::Kind::Landing) continue;
    EXPECT_NE(e.kind, last) << "at t = " << e.time;
    last = e.kind;
    EXPECT_LT(e.wob, 1e-3 * s.setup.top_axial.wob);
    ++contact_events;
  }
  EXPECT_GE(contact_events, 2 * static_cast<int>(cycles));
}

TEST(BitBounce, ModerateVardForceStaysOnBottom) {
  LoadedScene s = load_scene("drill_lab_vard.yaml", {"vard.amplitude=300 N", "vard.frequency=100 Hz", "time.duration=0.4",
                                                     "time.steady_after=0.2"});
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  const DrillFigures f = drill_figures(model, simulate(model));
  EXPECT_EQ(f.bounce_count, 0);
  EXPECT_EQ(f.time_off_bottom, 0.0);
}
