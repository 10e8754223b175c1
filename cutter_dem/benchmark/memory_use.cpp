#include "cutter_dem/benchmark/memory_use.hpp"

#include <sys/resource.h>

#include <fstream>
#include <string>

namespace drillsim::dem {

std::size_t peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::size_t>(u.ru_maxrss) * 1024;  // ru_maxrss is in KiB on Linux
}

std::size_t current_rss_bytes() {
  std::ifstream f("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * 4096;
}

}  // namespace drillsim::dem
