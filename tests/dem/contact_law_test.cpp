// The linear contact law: F_n = k_n δ, incremental shear capped by μ F_n, no tension, dashpots.
#include <gtest/gtest.h>

#include "cutter_dem/engine/contact_law.hpp"

using namespace drillsim::dem;

TEST(LinearContact, NormalForceIsStiffnessTimesOverlap) {
  const ContactCoefficients c{2e8, 5e7, 0.5, 0.0, 0.0};
  const ContactResponse r = linear_contact(1e-5, 0.0, 0.0, 0.0, c, 1e-7);
  EXPECT_DOUBLE_EQ(r.normal, 2e8 * 1e-5);
  EXPECT_DOUBLE_EQ(r.shear, 0.0);
}

TEST(LinearContact, NoForceAndNoStateWithoutOverlap) {
  const ContactCoefficients c{2e8, 5e7, 0.5, 1.0, 1.0};
  const ContactResponse r = linear_contact(-1e-6, -1.0, 1.0, 123.0, c, 1e-7);
  EXPECT_EQ(r.normal, 0.0);
  EXPECT_EQ(r.shear_spring, 0.0);
}

TEST(LinearContact, ShearGrowsIncrementallyWithTangentialDisplacement) {
  const ContactCoefficients c{2e8, 5e7, 0.5, 0.0, 0.0};
  const double dt = 1e-7, vt = 0.01;
  double fs = 0.0;
  for (int k = 0; k < 10; ++k) fs = linear_contact(1e-5, 0.0, vt, fs, c, dt).shear_spring;
  EXPECT_NEAR(fs, 5e7 * vt * dt * 10, 1e-9);
}

TEST(LinearContact, FrictionCapsShearAtMuTimesNormalAndCountsSlipEnergy) {
  const ContactCoefficients c{2e8, 5e7, 0.5, 0.0, 0.0};
  const double cap = 0.5 * 2e8 * 1e-5;
  const ContactResponse r = linear_contact(1e-5, 0.0, 10.0, 0.9 * cap, c, 1e-6);  // trial far beyond the cap
  EXPECT_DOUBLE_EQ(r.shear_spring, cap);
  const ContactResponse back = linear_contact(1e-5, 0.0, -10.0, -0.9 * cap, c, 1e-6);
  EXPECT_DOUBLE_EQ(back.shear_spring, -cap);
  // slip distance (trial - cap)/ks at force cap
  const double trial = 0.9 * cap + 5e7 * 10.0 * 1e-6;
  EXPECT_NEAR(r.slip_energy, (trial - cap) / 5e7 * cap, 1e-12);
}

TEST(LinearContact, NeverPullsWithoutABondEvenWithDamping) {
  const ContactCoefficients c{2e8, 5e7, 0.5, 1e5, 0.0};
  const ContactResponse r = linear_contact(1e-9, 10.0, 0.0, 0.0, c, 1e-7);  // opening fast
  EXPECT_EQ(r.normal, 0.0);
}

TEST(LinearContact, NormalDashpotAddsForceWhenClosing) {
  const ContactCoefficients c{2e8, 5e7, 0.5, 100.0, 0.0};
  const ContactResponse r = linear_contact(1e-5, -2.0, 0.0, 0.0, c, 1e-7);
  EXPECT_DOUBLE_EQ(r.normal, 2e8 * 1e-5 + 200.0);
  EXPECT_NEAR(r.dashpot_energy, 200.0 * 2.0 * 1e-7, 1e-15);
}
