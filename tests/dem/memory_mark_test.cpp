// The memory mark (cutter_dem/benchmark/memory_use.hpp; decision 97): what a run adds above the process is
// the peak resident set after the mark less the resident set at it — memory touched after the mark counts,
// an earlier and higher peak of the same process (freed before the mark) does not.
#include <gtest/gtest.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstring>

#include "cutter_dem/benchmark/memory_use.hpp"

namespace {

using drillsim::dem::MemoryMark;

constexpr std::size_t kMiB = 1024 * 1024;

/// Maps and touches `bytes` (every page resident), then unmaps them: the resident set rises and falls back.
void touch_and_release(std::size_t bytes) {
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(p, MAP_FAILED);
  std::memset(p, 1, bytes);
  ::munmap(p, bytes);
}

TEST(MemoryMark, PeakAboveTheMarkCountsMemoryTouchedAfterIt) {
  const MemoryMark m = MemoryMark::now();
  ASSERT_TRUE(m.taken());
  touch_and_release(48 * kMiB);
  // 48 MiB touched after the mark, within the few MiB the test binary itself may move meanwhile.
  EXPECT_GE(m.peak_above_bytes(), 47 * kMiB);
  EXPECT_LE(m.peak_above_bytes(), 56 * kMiB);
  EXPECT_GE(m.process_peak_bytes(), m.rss_bytes + m.peak_above_bytes());
}

TEST(MemoryMark, AnEarlierHigherPeakOfTheProcessDoesNotCount) {
  touch_and_release(96 * kMiB);  // the process's peak, freed before the mark
  const MemoryMark m = MemoryMark::now();
  touch_and_release(16 * kMiB);
  EXPECT_GE(m.peak_above_bytes(), 15 * kMiB);
  if (!m.high_water_reset) GTEST_SKIP() << "the kernel refused to reset the high-water mark: the figure is an upper bound";
  EXPECT_LE(m.peak_above_bytes(), 24 * kMiB);
  // The whole process's peak keeps the earlier one.
  EXPECT_GE(m.process_peak_bytes(), m.peak_before_bytes);
  EXPECT_GE(m.peak_before_bytes, 96 * kMiB);
}

}  // namespace
