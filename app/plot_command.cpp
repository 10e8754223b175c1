#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/progress.hpp"

namespace drillsim::app {
namespace fs = std::filesystem;

namespace {
// The plot scripts live in app/plots/<scene kind>.py; DRILLSIM_PLOT_DIR overrides the folder
// (for an installed copy). They use Debian's python3 with numpy, h5py and matplotlib.
fs::path plot_script_dir() {
  if (const char* env = std::getenv("DRILLSIM_PLOT_DIR")) return env;
  return fs::path(DRILLSIM_SOURCE_DIR) / "app" / "plots";
}
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

int plot_command(const fs::path& dir) {
  const fs::path summary_file = dir / "summary.json";
  std::ifstream in(summary_file);
  if (!in) {
    std::fprintf(stderr, "drillsim: bad input: %s: no summary.json (not a finished run?)\n", dir.string().c_str());
    return 2;
  }
  std::string kind;
  try {
    kind = nlohmann::json::parse(in).at("scene").get<std::string>();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drillsim: bad input: %s: %s\n", summary_file.string().c_str(), e.what());
    return 2;
  }
  const fs::path script = plot_script_dir() / (kind + ".py");
  if (!fs::exists(script)) {
    inform(fmt::format("no plots for scene kind '{}' ({} missing)", kind, script.string()));
    return 0;
  }
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = fmt::format("{} {} {}", python, shell_quote(script.string()), shell_quote(dir.string()));
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "drillsim: plotting failed (%s exited with %d); the results themselves are complete\n",
                 script.string().c_str(), rc);
    return 1;
  }
  return 0;
}

}  // namespace drillsim::app
