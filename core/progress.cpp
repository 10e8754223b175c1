#include "core/progress.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>

#include <fmt/format.h>

namespace drillsim {
namespace {
std::atomic<bool> g_quiet{false};

std::string format_duration(double s) {
  if (!(s >= 0.0) || s > 1e7) return "--";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}
}  // namespace

void Progress::set_quiet(bool quiet) { g_quiet = quiet; }
bool Progress::quiet() { return g_quiet; }

void inform(const std::string& message, bool always) {
  if (g_quiet && !always) return;
  std::fprintf(stderr, "%s\n", message.c_str());
  std::fflush(stderr);
}

Progress::Progress(std::string label, double total, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), tty_(::isatty(STDERR_FILENO) != 0) {
  start_ = last_ = std::chrono::steady_clock::now();
}

Progress::~Progress() {
  if (!finished_) finish();
}

void Progress::update(double done, const std::string& note) {
  if (g_quiet) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < (tty_ ? 0.1 : 5.0)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = total_ > 0 ? std::min(1.0, done / total_) : 0.0;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double left = rate > 0 ? (total_ - done) / rate : -1.0;
  if (tty_) {
    const int width = 30;
    const int filled = static_cast<int>(frac * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%s [%s] %5.1f%%  %.3g %s/s  left %s %s\033[K", label_.c_str(), bar.c_str(), 100 * frac,
                 rate, unit_.c_str(), format_duration(left).c_str(), note.c_str());
  } else {
    std::fprintf(stderr, "%s: %.1f%% (%.6g of %.6g %s), %.3g %s/s, left %s %s\n", label_.c_str(), 100 * frac, done,
                 total_, unit_.c_str(), rate, unit_.c_str(), format_duration(left).c_str(), note.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish(const std::string& note) {
  if (finished_) return;
  finished_ = true;
  if (g_quiet) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s: done in %s %s\n", label_.c_str(), format_duration(elapsed).c_str(), note.c_str());
  std::fflush(stderr);
}

}  // namespace drillsim
