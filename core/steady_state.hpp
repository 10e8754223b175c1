#pragma once
// The steady part of a noisy time series and the uncertainty of its mean.
//
// Transient: found by MSER-5 (White, 1997, "An effective truncation heuristic for bias reduction in
// simulation output", Simulation 69(6):323–334; Hoad, Robinson & Davies 2010 recommend it): the
// series is averaged in batches of 5 samples Y_1..Y_n, and the truncation d (in batches, d ≤ n/2)
// that minimises  MSER(d) = Σ_{i>d} (Y_i − Ȳ_d)² / (n − d)²  is taken as the end of the transient.
//
// Standard error: batch means (e.g. Law & Kelton, "Simulation Modeling and Analysis", ch. 9): the
// steady samples are cut into k equal consecutive batches (k = 10..30, fewer when short), and
//   SE = sd(batch means) / sqrt(k).
// This accounts for the strong autocorrelation of DEM and ODE signals, which the naive sd/sqrt(n)
// would understate by orders of magnitude.
#include <cstddef>
#include <vector>

namespace drillsim {

struct SteadyStateEstimate {
  std::size_t start_index = 0;  // first sample of the steady window
  double mean = 0.0;            // mean over the steady window
  double stderr_ = 0.0;         // batch-means standard error of that mean
  std::size_t batches = 0;      // batches used for the standard error (0: too short to tell)
};

/// MSER-5 truncation index (a sample index). Series shorter than 10 samples: 0.
std::size_t mser5_truncation(const std::vector<double>& y);

/// Mean and batch-means standard error of y[start..]; `batches` ≤ 0 chooses k automatically.
SteadyStateEstimate batch_means(const std::vector<double>& y, std::size_t start, int batches = 0);

/// Both steps: truncation by MSER-5, then batch means over the rest.
SteadyStateEstimate steady_state(const std::vector<double>& y);

/// Mean of y over [start, end) (time samples on a uniform grid).
double mean_of(const std::vector<double>& y, std::size_t start, std::size_t end);

}  // namespace drillsim
