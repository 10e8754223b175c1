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
