#include "cutter_dem/benchmark/memory_use.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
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
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

namespace {
/// A "Vm...:  N kB" line of /proc/self/status, bytes; 0 when it cannot be read.
std::size_t status_bytes(const std::string& field) {
  std::ifstream f("/proc/self/status");
  std::string key;
  while (f >> key) {
    if (key == field) {
      std::size_t kib = 0;
      f >> kib;
      return kib * 1024;
    }
    f.ignore(1 << 12, '\n');
  }
  return 0;
}
}  // namespace

std::size_t resident_high_water_bytes() { return status_bytes("VmHWM:"); }

bool reset_resident_high_water() {
  std::ofstream f("/proc/self/clear_refs");
  if (!f) return false;
  f << "5";
  f.flush();
  return static_cast<bool>(f);
}

MemoryMark MemoryMark::now() {
  MemoryMark m;
  m.peak_before_bytes = peak_rss_bytes();
  m.high_water_reset = reset_resident_high_water() && resident_high_water_bytes() > 0;
  // From the same file as the high-water mark (statm's count may lag /proc/self/status's by some pages).
  m.rss_bytes = m.high_water_reset ? status_bytes("VmRSS:") : current_rss_bytes();
  return m;
}

std::size_t MemoryMark::peak_since_bytes() const {
  if (!taken()) return 0;
  return high_water_reset ? resident_high_water_bytes() : peak_rss_bytes();
}

std::size_t MemoryMark::peak_above_bytes() const {
  const std::size_t p = peak_since_bytes();
  return p > rss_bytes ? p - rss_bytes : 0;
}

std::size_t MemoryMark::process_peak_bytes() const {
  return std::max({peak_before_bytes, peak_rss_bytes(), peak_since_bytes()});
}

}  // namespace drillsim::dem
