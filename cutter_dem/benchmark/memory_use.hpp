#pragma once
// Memory figures of the process (Linux): peak and current resident set size, bytes, and a mark from
// which what a run adds to the process is measured (the cut's summary, decision 97).
#include <cstddef>

namespace drillsim::dem {
std::size_t peak_rss_bytes();     // getrusage ru_maxrss: the process's peak so far (see MemoryMark)
std::size_t current_rss_bytes();  // /proc/self/statm: resident now

/// The resident set's high-water mark of the address space (VmHWM of /proc/self/status), bytes; 0
/// when it cannot be read. Unlike ru_maxrss it excludes the image the process had before it exec'ed
/// (drillsim re-executes itself once at start), and a reset moves it down to the present.
std::size_t resident_high_water_bytes();

/// Resets the high-water mark to the present resident set (writes "5" to /proc/self/clear_refs,
/// Linux >= 4.0; nothing else is cleared). False where the kernel refuses it.
bool reset_resident_high_water();

/// The process's memory at one moment, e.g. just before a cut's specimen is built. Taking the mark
/// resets the high-water mark, so that the peak from then on is the run's own even in a process that
/// peaked higher earlier (a test binary, a sweep); the whole process's peak is kept in peak_before.
struct MemoryMark {
  std::size_t rss_bytes = 0;          // resident at the mark (VmRSS, the high-water mark's own count)
  std::size_t peak_before_bytes = 0;  // ru_maxrss at the mark: the process's peak until then
  bool high_water_reset = false;      // VmHWM was reset at the mark
  bool taken() const { return rss_bytes > 0; }
  static MemoryMark now();
  /// The peak resident set since the mark, bytes: VmHWM when it was reset, else ru_maxrss (then an upper
  /// bound: it includes any earlier, higher peak).
  std::size_t peak_since_bytes() const;
  /// peak_since_bytes() − rss_bytes (0 when not taken): the memory the run added above the process.
  std::size_t peak_above_bytes() const;
  /// The whole process's peak so far: the largest of peak_before_bytes, ru_maxrss (which a reset lowers) and
  /// peak_since_bytes() (the kernel's two counts may differ by some pages).
  std::size_t process_peak_bytes() const;
};
}  // namespace drillsim::dem
