#pragma once
// v[k] ← v[order[k]] for every k (order a permutation of 0..v.size()−1), in place: cycle by cycle, so
// that no copy of the array is held beside it (a copy of the bonds' properties, 72 B per bond, at a
// rebuild was a bonded cut's memory peak: issue 17 item 4). Values are only moved, never computed:
// the result is bit for bit that of permuting through a copy. `done` is scratch (resized here).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace drillsim::dem {

template <class T>
void permute_in_place(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<bool>& done) {
  const std::size_t n = order.size();
  done.assign(n, false);
  for (std::size_t s = 0; s < n; ++s) {
    if (done[s]) continue;
    T first = std::move(v[s]);
    std::size_t j = s;
    for (std::size_t k = order[j]; k != s; j = k, k = order[j]) {  // the cycle through s: v[j] ← v[order[j]]
      v[j] = std::move(v[k]);
      done[j] = true;
    }
    v[j] = std::move(first);  // order[j] == s
    done[j] = true;
  }
}

}  // namespace drillsim::dem
