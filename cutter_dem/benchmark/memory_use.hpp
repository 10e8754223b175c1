#pragma once
// Memory figures of the process (Linux): peak and current resident set size, bytes.
#include <cstddef>

namespace drillsim::dem {
std::size_t peak_rss_bytes();
std::size_t current_rss_bytes();
}  // namespace drillsim::dem
