#pragma once
// Fixed chunking of loops, so that sums over particles or pairs are taken in the same order
// whatever the number of threads: each chunk is summed serially, the chunk sums in chunk order.
#include <cstddef>
#include <vector>

namespace drillsim::dem {

inline constexpr std::size_t kChunk = 2048;

inline std::size_t chunk_count(std::size_t n) { return (n + kChunk - 1) / kChunk; }

/// Sum of chunk partials in chunk order.
inline double ordered_sum(const std::vector<double>& partial, std::size_t chunks) {
  double s = 0.0;
  for (std::size_t c = 0; c < chunks; ++c) s += partial[c];
  return s;
}

}  // namespace drillsim::dem

namespace drillsim::dem {

/// Runs f(0..n-1), spread over the OpenMP threads when `parallel` (static schedule), else on the
/// calling thread with no OpenMP call at all (a parallel region costs microseconds, which
/// dominates small worlds, and far more on an oversubscribed machine).
template <class F>
void parallel_for(std::size_t n, bool parallel, F&& f) {
  if (parallel) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) f(i);
  } else {
    for (std::size_t i = 0; i < n; ++i) f(i);
  }
}

}  // namespace drillsim::dem
