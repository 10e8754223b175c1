// The critical timestep Δt_c = min sqrt(m/k) (bonds included): a requested timestep above it is
// refused with a message naming it; a run that blows up stops naming the step, time and cause.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "cutter_dem/engine/world.hpp"
#include "dem_test_util.hpp"

using namespace drillsim::dem;
using drillsim::SimulationError;

namespace {
std::string error_of(World& w, long steps) {
  try {
    w.run(steps);
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Timestep, CriticalTimestepOfTwoTouchingDisksIsSqrtMassOverStiffness) {
  World w;
  ContactModel m;
  m.kn = 1e8;
  m.stiffness_ratio = 1e12;  // shear spring negligible
  w.set_contact_model(m);
  w.add_particle(0, 0, 1e-3, 2600.0);
  w.add_particle(1.9e-3, 0, 1e-3, 2600.0);
  w.prepare();
  const double mass = 2600.0 * M_PI * 1e-6;
  EXPECT_NEAR(w.critical_timestep(), std::sqrt(mass / 1e8), 1e-6 * std::sqrt(mass / 1e8));
  EXPECT_NEAR(w.timestep(), 0.8 * w.critical_timestep(), 1e-18);
}

TEST(Timestep, RequestedTimestepAboveCriticalIsRefused) {
  World probe = test_worlds::random_cluster(100, 1);
  probe.prepare();
  World w = test_worlds::random_cluster(100, 1);
  w.settings().fixed_timestep = 1.5 * probe.critical_timestep();
  const std::string msg = error_of(w, 1);
  EXPECT_NE(msg.find("above the critical timestep"), std::string::npos) << msg;
  EXPECT_NE(msg.find("refused"), std::string::npos) << msg;
  EXPECT_EQ(w.step_count(), 0);
}

TEST(Timestep, TimestepJustBelowCriticalKeepsEnergyBounded) {
  World probe = test_worlds::random_cluster(100, 1);
  probe.prepare();
  World w = test_worlds::random_cluster(100, 1);
  w.settings().fixed_timestep = 0.95 * probe.critical_timestep();
  w.prepare();
  const double e0 = w.energy().stored();
  EXPECT_EQ(error_of(w, 2000), "");
  EXPECT_LT(w.energy().stored(), 1.01 * e0);  // damped contacts: energy can only fall
}

TEST(Timestep, DivergingRunStopsNamingStepTimeAndCause) {
  // Stiffness far above what the fixed timestep was chosen for: a blow-up, not a refusal, because
  // the contacts only appear after the run started.
  WorldSettings s;
  s.fixed_timestep = 1e-5;
  s.skin = 1e-5;
  World w(s);
  ContactModel m;
  m.kn = 1e10;
  w.set_contact_model(m);
  w.add_particle(0, 0, 1e-3, 2600.0);
  w.add_particle(2.2e-3, 0, 1e-3, 2600.0);
  w.particles().vx[0] = 5.0;
  const std::string msg = error_of(w, 1000);
  EXPECT_TRUE(msg.find("diverged at step") != std::string::npos ||
              msg.find("above the critical timestep") != std::string::npos)
      << msg;
  EXPECT_NE(msg.find("step "), std::string::npos) << msg;
  EXPECT_NE(msg.find("t = "), std::string::npos) << msg;
  EXPECT_NE(msg.find("timestep"), std::string::npos) << msg;
}
