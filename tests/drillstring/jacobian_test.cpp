// The analytic banded Jacobian equals finite differences of the right-hand side, for every top
// boundary and top drive, on a state away from equilibrium (the bit on bottom, turning).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "drill_test_support.hpp"
#include "drillstring/drill_model.hpp"

using namespace drill_test;

namespace {
void check_jacobian(const std::vector<std::string>& overrides) {
  LoadedScene s = load_scene("drill_lab_vard.yaml", overrides);
  auto bit = make_bit(s.bit);
  const DrillModel model(s.setup, *bit);
  const int N = model.size();
  std::vector<double> y(N), f0(N), f1(N);
  model.initial_state(y.data());
  // disturb every state a little (keeps the bit on bottom: penetration ~ 30 µm)
  for (int i = 0; i < N; ++i) y[i] += 1e-7 * std::sin(1.0 + i) + 0.0;
  for (int j = 0; j < model.layout().nodes; ++j) y[model.layout().w(j)] += 0.5 * std::cos(j);
  const double t = 0.0123;
  std::map<std::pair<int, int>, double> J;
  model.jacobian(t, y.data(), [&](int i, int j, double v) { J[{i, j}] += v; });
  model.rhs(t, y.data(), f0.data());
  double worst = 0.0;
  for (int j = 0; j < N; ++j) {
    const double h = 1e-7 * std::max(1e-3, std::abs(y[j]));
    std::vector<double> yp = y;
    yp[j] += h;
    model.rhs(t, yp.data(), f1.data());
    std::vector<double> ym = y;
    ym[j] -= h;
    std::vector<double> f2(N);
    model.rhs(t, ym.data(), f2.data());
    for (int i = 0; i < N; ++i) {
      const double fd = (f1[i] - f2[i]) / (2 * h);
      const double an = J.count({i, j}) ? J[{i, j}] : 0.0;
      const double scale = std::max({std::abs(fd), std::abs(an), 1e-6});
      const double rel = std::abs(fd - an) / scale;
      if (std::abs(fd - an) > 1e-6 * 1e3 && rel > 1e-3) ADD_FAILURE() << "J(" << i << "," << j << "): analytic " << an << " fd " << fd;
      worst = std::max(worst, rel);
    }
  }
}
}  // namespace

TEST(AnalyticJacobian, MatchesFiniteDifferencesHookLoadStiffDrive) { check_jacobian({}); }
TEST(AnalyticJacobian, MatchesFiniteDifferencesBlockSpeed) { check_jacobian({"operation.hook.mode=block_speed", "operation.hook.line_damping=1000"}); }
TEST(AnalyticJacobian, MatchesFiniteDifferencesAutoDrillerPiMotor) {
  check_jacobian({"operation.hook.mode=auto_driller", "operation.hook.line_damping=500", "operation.top_drive.mode=pi_motor",
                  "operation.top_drive.inertia=0.5"});
}
