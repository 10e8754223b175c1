#pragma once
// Progress of long work: on a terminal a bar with rate and time left, redrawn at most 10 times a
// second; elsewhere (logs, CI) one line every few seconds. Silent when quiet. Thread-safe to call
// from the thread that owns the loop only (call `update` from outside parallel regions).
#include <chrono>
#include <string>

namespace drillsim {

class Progress {
 public:
  /// `total` in `unit`s (e.g. steps, cases); `label` names the work ("UCS test").
  Progress(std::string label, double total, std::string unit);
  ~Progress();
  void update(double done, const std::string& note = {});
  void finish(const std::string& note = {});
  /// Global switch set by --quiet.
  static void set_quiet(bool quiet);
  static bool quiet();

 private:
  std::string label_, unit_;
  double total_;
  bool tty_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

/// A message to the user on stderr (suppressed by --quiet unless `always`).
void inform(const std::string& message, bool always = false);

}  // namespace drillsim
