// Steady state: MSER-5 finds the end of a decaying transient; the batch-means standard error of an
// autocorrelated series matches its known value (an AR(1) process), where sd/sqrt(n) would not.
#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"
#include "core/steady_state.hpp"

using namespace drillsim;

TEST(SteadyState, Mser5FindsTheEndOfAnExponentialTransient) {
  Random rng(7);
  std::vector<double> y(4000);
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] = 1.0 + 5.0 * std::exp(-static_cast<double>(i) / 100.0) + 0.05 * rng.normal();
  }
  const std::size_t d = mser5_truncation(y);
  // The transient falls below the noise (0.05) after about 100·ln(100) ≈ 460 samples.
  EXPECT_GT(d, 200u);
  EXPECT_LT(d, 1200u);
  const auto e = steady_state(y);
  EXPECT_NEAR(e.mean, 1.0, 0.01);
}

TEST(SteadyState, NoTransientIsTruncatedLittle) {
  Random rng(3);
  std::vector<double> y(2000);
  for (auto& v : y) v = 2.0 + rng.normal();
  EXPECT_LT(mser5_truncation(y), 500u);
}

TEST(SteadyState, BatchMeansStandardErrorMatchesAnAR1Process) {
  // y_i = φ y_{i−1} + e_i with sd(e) = 1: the variance of the mean of n samples is
  // σ²/n · (1+φ)/(1−φ) with σ² = 1/(1−φ²). Repeat to check the estimate's typical size.
  const double phi = 0.95;
  const std::size_t n = 200000;
  const double sigma2 = 1.0 / (1.0 - phi * phi);
  const double exact_se = std::sqrt(sigma2 / static_cast<double>(n) * (1 + phi) / (1 - phi));
  Random rng(11);
  double sum_se = 0;
  const int reps = 20;
  for (int r = 0; r < reps; ++r) {
    std::vector<double> y(n);
    double x = 0;
    for (auto& v : y) {
      x = phi * x + rng.normal();
      v = x;
    }
    sum_se += batch_means(y, 0).stderr_;
  }
  const double mean_se = sum_se / reps;
  EXPECT_NEAR(mean_se, exact_se, 0.2 * exact_se);
  // The naive estimate would be about sqrt(39) ≈ 6 times smaller.
  EXPECT_GT(mean_se, 3.0 * std::sqrt(sigma2 / static_cast<double>(n)));
}

TEST(SteadyState, TooShortForAnErrorSaysSo) {
  const auto e = batch_means({1.0, 2.0, 3.0}, 0);
  EXPECT_DOUBLE_EQ(e.mean, 2.0);
  EXPECT_TRUE(std::isnan(e.stderr_));
  EXPECT_EQ(e.batches, 0u);
}
