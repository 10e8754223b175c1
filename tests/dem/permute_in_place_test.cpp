// permute_in_place moves each value where a permutation through a copy would, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "core/random.hpp"
#include "cutter_dem/engine/permute_in_place.hpp"

namespace drillsim::dem {
namespace {

template <class T>
std::vector<T> permuted_through_a_copy(const std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  return out;
}

TEST(PermuteInPlace, GivesWhatPermutingThroughACopyGivesForRandomPermutations) {
  Random rng(7);
  std::vector<bool> done;
  for (std::size_t n : {0u, 1u, 2u, 3u, 17u, 1000u}) {
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    for (std::size_t k = n; k > 1; --k)  // Fisher–Yates
      std::swap(order[k - 1], order[static_cast<std::size_t>(rng.uniform(0.0, 1.0) * static_cast<double>(k)) % k]);
    std::vector<double> v(n);
    for (auto& x : v) x = rng.normal();
    if (n > 2) { v[0] = -0.0; v[1] = std::numeric_limits<double>::quiet_NaN(); }
    const std::vector<double> expected = permuted_through_a_copy(v, order);
    permute_in_place(v, order, done);
    ASSERT_EQ(v.size(), expected.size());
    for (std::size_t k = 0; k < n; ++k)
      EXPECT_EQ(std::memcmp(&v[k], &expected[k], sizeof(double)), 0) << "n " << n << ", slot " << k;
  }
}

TEST(PermuteInPlace, HandlesTheIdentityAndOneLongCycle) {
  std::vector<bool> done;
  std::vector<int> v{10, 11, 12, 13, 14};
  permute_in_place(v, {0, 1, 2, 3, 4}, done);
  EXPECT_EQ(v, (std::vector<int>{10, 11, 12, 13, 14}));
  permute_in_place(v, {1, 2, 3, 4, 0}, done);  // v[k] ← v[k+1]: a rotation, one cycle of five
  EXPECT_EQ(v, (std::vector<int>{11, 12, 13, 14, 10}));
  permute_in_place(v, {1, 0, 3, 2, 4}, done);  // two swaps and a fixed point
  EXPECT_EQ(v, (std::vector<int>{12, 11, 14, 13, 10}));
}

}  // namespace
}  // namespace drillsim::dem
