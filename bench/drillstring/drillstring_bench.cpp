// Drillstring ODE benchmarks (figures recorded in docs/benchmarks.md, "## Drillstring"):
//   Field16Hz        the shipped field scene (2570 m, 16 Hz VARD tool): real-time factor, target >= 20
//   CostVsElements   the same with the element count scaled by 0.5 .. 4 (target: cost linear in nodes)
//   CostVsFrequency  the same with the tool at 4 .. 64 Hz (BDF steps follow the forcing period)
// Each reports realtime_factor (simulated / wall seconds), CVODE steps per simulated second and
// the number of nodes as counters. Run: build/bench/bench_drillstring --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <filesystem>

#include <fmt/format.h>

#include "core/config.hpp"
#include "drillstring/drill_figures.hpp"
#include "drillstring/drill_simulation.hpp"
#include "drillstring/drillstring_config.hpp"

namespace {
using namespace drillsim;
using namespace drillsim::drillstring;

void run_field(benchmark::State& state, const std::vector<std::string>& overrides) {
  const Config root = Config::load(std::filesystem::path(DRILLSIM_SOURCE_DIR) / "configs/scenes/drill_field_2500m.yaml", overrides);
  root.string("scene");
  const DrillSetup setup = read_drill_setup(root);
  const auto bit = make_bit(read_bit_spec(root.child_or_empty("bit"), setup.string));
  root.finish();
  const DrillModel model(setup, *bit);
  double sim = 0, wall = 0, cpu = 0, steps = 0;
  for (auto _ : state) {
    const DrillResult r = simulate(model);
    sim += r.simulated_time;
    wall += r.wall_seconds;
    cpu += r.cpu_seconds;
    steps += r.stats.steps;
    benchmark::DoNotOptimize(r.series.wob.back());
  }
  state.counters["realtime_factor"] = sim / wall;
  state.counters["realtime_factor_cpu"] = sim / cpu;
  state.counters["steps_per_sim_s"] = steps / sim;
  state.counters["nodes"] = model.chain().nodes();
  state.counters["wall_ms_per_sim_s_per_node"] = 1e3 * wall / sim / model.chain().nodes();
}

void Field16Hz(benchmark::State& state) { run_field(state, {"time.duration=10", "time.steady_after=2"}); }
BENCHMARK(Field16Hz)->Unit(benchmark::kMillisecond)->Iterations(2);

void CostVsElements(benchmark::State& state) {
  const double factor = state.range(0) / 100.0;
  run_field(state, {"time.duration=4", "time.steady_after=2", fmt::format("solver.element_factor={:g}", factor)});
}
BENCHMARK(CostVsElements)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond)->Iterations(1);

void CostVsFrequency(benchmark::State& state) {
  run_field(state, {"time.duration=4", "time.steady_after=2", fmt::format("vard.frequency={} Hz", state.range(0))});
}
BENCHMARK(CostVsFrequency)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(1);
}  // namespace
