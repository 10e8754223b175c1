// The drillstring's fidelity knob (solver.preset: coarse / default / fine = rtol 1e-3 / 1e-4 / 1e-6 with
// elements × 0.5 / 1 / 2) on the two reference drill cases of fidelity.md: the field string with its
// 16 Hz VARD tool (figure: WOB amplitude at the bit) and without a tool, in stick-slip (figure: bit-speed
// swing). Counters: the figure, its error against `fine`, and the real-time factor (CPU).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "core/config.hpp"
#include "drillstring/drill_figures.hpp"
#include "drillstring/drill_simulation.hpp"
#include "drillstring/drillstring_config.hpp"

namespace {
using namespace drillsim;
using namespace drillsim::drillstring;

struct Outcome {
  DrillFigures fig;
  double cpu = 0, sim = 0;
};

Outcome run(const std::string& scene, const std::string& preset, const std::vector<std::string>& extra) {
  std::vector<std::string> o = extra;
  o.push_back("solver.preset=" + preset);
  const Config root = Config::load(std::filesystem::path(DRILLSIM_SOURCE_DIR) / "configs/scenes" / scene, o);
  root.string("scene");
  const DrillSetup setup = read_drill_setup(root);
  const auto bit = make_bit(read_bit_spec(root.child_or_empty("bit"), setup.string));
  root.finish();
  const DrillModel model(setup, *bit);
  const DrillResult r = simulate(model);
  return {drill_figures(model, r), r.cpu_seconds, r.simulated_time};
}

const std::vector<std::string> kVard = {"time.duration=10", "time.steady_after=4"};
const std::vector<std::string> kStick = {"time.duration=40", "time.steady_after=20"};

void Fidelity(benchmark::State& state, const std::string& scene, const std::vector<std::string>& extra, bool vard) {
  static std::map<std::string, Outcome> fine;
  if (!fine.count(scene)) fine[scene] = run(scene, "fine", extra);
  const char* presets[] = {"coarse", "default", "fine"};
  const std::string preset = presets[state.range(0)];
  Outcome out;
  for (auto _ : state) out = run(scene, preset, extra);
  const double value = vard ? out.fig.wob_amplitude : out.fig.stick_slip_severity;
  const double ref = vard ? fine[scene].fig.wob_amplitude : fine[scene].fig.stick_slip_severity;
  state.SetLabel(preset);
  state.counters[vard ? "wob_amplitude_N" : "stick_slip_severity"] = value;
  state.counters["error_vs_fine"] = std::abs(value / ref - 1.0);
  state.counters["rop_error_vs_fine"] = std::abs(out.fig.mean_rop / fine[scene].fig.mean_rop - 1.0);
  state.counters["realtime_factor_cpu"] = out.sim / out.cpu;
}

void FidelityVard16Hz(benchmark::State& s) { Fidelity(s, "drill_field_2500m.yaml", kVard, true); }
void FidelityStickSlip(benchmark::State& s) { Fidelity(s, "drill_field_stick_slip.yaml", kStick, false); }
BENCHMARK(FidelityVard16Hz)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(FidelityStickSlip)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kMillisecond);
}  // namespace
