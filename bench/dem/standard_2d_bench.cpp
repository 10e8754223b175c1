// The standard unbonded 2D problem (bench/data/settled_xyr.txt.gz, 20,000 disks): particle-steps
// per second for 1 and 2 threads. Target: >= 2.5e7 per core, >= 1.8x from 1 to 2 threads.
// The full 10,000-step run with its summary is `drillsim run configs/scenes/bench_standard_2d.yaml`.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "cutter_dem/benchmark/standard_2d.hpp"

namespace {
using namespace drillsim::dem;

void BM_Standard2dUnbonded(benchmark::State& state) {
  static const std::vector<Disk> disks = read_disks(DRILLSIM_SOURCE_DIR "/bench/data/settled_xyr.txt.gz");
  omp_set_num_threads(static_cast<int>(state.range(0)));
  World world = make_standard_2d_world(disks, {});
  world.prepare();
  world.run(50);  // warm up: first rebuild, caches
  for (auto _ : state) world.run(100);
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(disks.size()) * 100.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes_per_particle"] = static_cast<double>(world.memory_bytes()) / static_cast<double>(disks.size());
}
BENCHMARK(BM_Standard2dUnbonded)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
