// The VARD tool's force reaches the bit amplified near a resonance of the string on its bit–rock
// contact: sweeping the tool frequency, the transmissibility (bit WOB amplitude / tool force
// amplitude) peaks within a few per cent of an axial natural frequency of the chain with a free
// top (constant hook load) and the contact stiffness at the bit.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "drill_test_support.hpp"
#include "drillstring/drill_figures.hpp"
#include "drillstring/drill_simulation.hpp"
#include "drillstring/lumped_chain.hpp"

using namespace drill_test;

namespace {
double transmissibility(double f) {
  LoadedScene s = load_scene("drill_lab_vard.yaml", {"vard.amplitude=100 N", "vard.frequency=" + std::to_string(f),
                                                     "time.duration=0.4", "time.steady_after=0.25",
                                                     "time.output_interval=0.05 ms", "solver.rtol=1e-5"});
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  return drill_figures(model, simulate(model)).vard_transmissibility;
}
}  // namespace

TEST(VardResonance, TransmissibilityPeaksNearAStringResonance) {
  LoadedScene s = load_scene("drill_lab_vard.yaml");
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  const auto modes = natural_frequencies(model.chain(), Motion::Axial, 0.0, s.setup.contact.stiffness, 4);
  ASSERT_GE(modes.size(), 2u);
  const double f1 = modes[0];
  std::vector<double> fs, ts;
  for (double x = 0.6; x <= 1.41; x += 0.05) {
    fs.push_back(x * f1);
    ts.push_back(transmissibility(x * f1));
  }
  const auto peak = std::max_element(ts.begin(), ts.end()) - ts.begin();
  RecordProperty("modes_Hz", fmt::format("{:.1f} {:.1f} {:.1f}", modes[0], modes[1], modes.size() > 2 ? modes[2] : 0.0));
  RecordProperty("peak_Hz", fmt::format("{:.1f} (transmissibility {:.2f}; ends {:.2f}, {:.2f})", fs[peak], ts[peak], ts.front(), ts.back()));
  EXPECT_GT(peak, 0);
  EXPECT_LT(peak, static_cast<long>(ts.size()) - 1) << "the peak is inside the sweep";
  EXPECT_NEAR(fs[peak] / f1, 1.0, 0.06) << "peak at " << fs[peak] << " Hz, first mode " << f1 << " Hz";
  EXPECT_GT(ts[peak], 1.5 * ts.front());
  EXPECT_GT(ts[peak], 1.5 * ts.back());
}
