#include "bit_model/bit_sweep.hpp"

#include <chrono>

namespace drillsim::bit {

LayoutRun run_sweep(BitModel& model, const SweepSpec& spec, const std::function<void(std::size_t)>& progress) {
  LayoutRun run;
  using clock = std::chrono::steady_clock;
  std::size_t done = 0;
  for (double bhp : spec.bhp) {
    for (double rpm : spec.rpm) {
      std::vector<double> warm;
      double warm_wob = 0;
      for (double wob : spec.wob) {
        const OperatingPoint op{wob, rpm, bhp};
        const auto t0 = clock::now();
        PointReport r = analyse_operating_point(model, op, false);
        const auto t1 = clock::now();
        if (spec.settle) {
          std::vector<double> start;
          if (!warm.empty() && warm_wob > 0 && wob > 0) {
            start = warm;
            for (auto& F : start) F *= wob / warm_wob;
          }
          PointReport s = analyse_operating_point(model, op, true, start.empty() ? nullptr : &start);
          r = std::move(s);
          warm = r.settle.forces;
          warm_wob = wob;
        }
        const auto t2 = clock::now();
        run.loaded_seconds += std::chrono::duration<double>(t1 - t0).count();
        run.settled_seconds += std::chrono::duration<double>(t2 - t1).count();
        run.points.push_back(std::move(r));
        if (progress) progress(++done);
      }
    }
  }
  return run;
}

std::string safe_name(const std::string& name) {
  std::string s;
  for (char c : name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return s.empty() ? "layout" : s;
}

}  // namespace drillsim::bit
