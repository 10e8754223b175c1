#include "core/cache_dir.hpp"

#include <cstdlib>

namespace drillsim {
std::filesystem::path cache_dir(const std::string& kind) {
  namespace fs = std::filesystem;
  fs::path base;
  if (const char* d = std::getenv("DRILLSIM_CACHE_DIR"); d && *d) {
    base = d;
  } else if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) {
    base = fs::path(x) / "drillsim";
  } else if (const char* h = std::getenv("HOME"); h && *h) {
    base = fs::path(h) / ".cache" / "drillsim";
  } else {
    base = ".drillsim-cache";
  }
  const fs::path dir = base / kind;
  fs::create_directories(dir);
  return dir;
}
}  // namespace drillsim
