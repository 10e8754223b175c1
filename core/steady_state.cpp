#include "core/steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace drillsim {

double mean_of(const std::vector<double>& y, std::size_t start, std::size_t end) {
  end = std::min(end, y.size());
  if (start >= end) return std::nan("");
  double s = 0.0;
  for (std::size_t i = start; i < end; ++i) s += y[i];
  return s / static_cast<double>(end - start);
}

std::size_t mser5_truncation(const std::vector<double>& y) {
  constexpr std::size_t b = 5;
  const std::size_t n = y.size() / b;
  if (n < 2) return 0;
  std::vector<double> Y(n);
  for (std::size_t i = 0; i < n; ++i) Y[i] = mean_of(y, i * b, (i + 1) * b);
  // Suffix sums give every MSER(d) in O(n).
  std::vector<double> s1(n + 1, 0.0), s2(n + 1, 0.0);
  for (std::size_t i = n; i-- > 0;) {
    s1[i] = s1[i + 1] + Y[i];
    s2[i] = s2[i + 1] + Y[i] * Y[i];
  }
  std::size_t best = 0;
  double best_v = std::numeric_limits<double>::infinity();
  for (std::size_t d = 0; d <= n / 2; ++d) {
    const double m = static_cast<double>(n - d);
    const double mean = s1[d] / m;
    const double ss = std::max(0.0, s2[d] - m * mean * mean);
    const double v = ss / (m * m);
    if (v < best_v) {
      best_v = v;
      best = d;
    }
  }
  return best * b;
}

SteadyStateEstimate batch_means(const std::vector<double>& y, std::size_t start, int batches) {
  SteadyStateEstimate e;
  e.start_index = start;
  const std::size_t n = y.size() > start ? y.size() - start : 0;
  e.mean = mean_of(y, start, y.size());
  std::size_t k = batches > 0 ? static_cast<std::size_t>(batches) : std::clamp<std::size_t>(n / 10, 0, 20);
  if (k < 4 || n < 2 * k) {
    e.stderr_ = std::nan("");
    e.batches = 0;
    return e;
  }
  const std::size_t len = n / k;
  const std::size_t first = y.size() - k * len;  // drop the oldest leftover samples
  std::vector<double> m(k);
  for (std::size_t j = 0; j < k; ++j) m[j] = mean_of(y, first + j * len, first + (j + 1) * len);
  double mm = 0;
  for (double v : m) mm += v;
  mm /= static_cast<double>(k);
  double ss = 0;
  for (double v : m) ss += (v - mm) * (v - mm);
  e.stderr_ = std::sqrt(ss / static_cast<double>(k - 1)) / std::sqrt(static_cast<double>(k));
  e.batches = k;
  return e;
}

SteadyStateEstimate steady_state(const std::vector<double>& y) { return batch_means(y, mser5_truncation(y)); }

}  // namespace drillsim
