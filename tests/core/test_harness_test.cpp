// The suite never touches the user's cache: ctest points DRILLSIM_CACHE_DIR at the build's own
// test-cache folder, which the fresh_cache fixture empties before the run (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/cache_dir.hpp"

namespace drillsim {

TEST(TestHarness, CacheIsTheRunsOwnFolderNotTheUsers) {
  namespace fs = std::filesystem;
  const char* dir = std::getenv("DRILLSIM_CACHE_DIR");
  ASSERT_NE(dir, nullptr) << "run the tests through ctest: it sets the test cache";
  const fs::path expected = fs::path(DRILLSIM_BINARY_DIR) / "test-cache";
  EXPECT_EQ(fs::weakly_canonical(dir), fs::weakly_canonical(expected));
  const fs::path specimens = cache_dir("specimens");
  EXPECT_EQ(fs::weakly_canonical(specimens).parent_path(), fs::weakly_canonical(expected));
  if (const char* home = std::getenv("HOME"); home && *home) {
    const std::string h = fs::weakly_canonical(home).string() + "/.cache";
    EXPECT_NE(fs::weakly_canonical(specimens).string().rfind(h, 0), 0u) << "the user's cache is used";
  }
}

}  // namespace drillsim
