#include "app/portable_math.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace drillsim::app {

namespace {
constexpr const char* kPin = "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4";
}

bool portable_math_pinned() {
  const char* t = std::getenv("GLIBC_TUNABLES");
  return t && std::string(t).find(kPin) != std::string::npos;
}

void pin_portable_math(char** argv) {
  if (portable_math_pinned()) return;
  if (const char* n = std::getenv("DRILLSIM_NATIVE_MATH"); n && std::string(n) == "1") return;
  const char* old = std::getenv("GLIBC_TUNABLES");
  const std::string value = old && *old ? std::string(old) + ":" + kPin : std::string(kPin);
  setenv("GLIBC_TUNABLES", value.c_str(), 1);
  execv("/proc/self/exe", argv);
  // Only reached when the re-execution failed: go on with the machine's own libm paths.
  std::fprintf(stderr, "drillsim: note: could not pin libm to its portable paths; results may differ between "
                       "machines (docs/reproducibility.md)\n");
}

}  // namespace drillsim::app
