// A bonded Carthage limestone specimen of about 20,000 grains under compression (issue #2, 5(b)):
// the UCS test's specimen at the design's finest grain size, R_min 0.2 mm in 50 × 100 mm — a
// genesis v2 specimen of 18,490 grains (porosity 0.16, 4.0 touching pairs per grain), made once
// (~1.5 min on the 2-core box, 2 threads) and then reused from cache_dir("specimens") — bonded
// on every touching pair with the design's defaults, between two platens that close at 0.05 m/s
// each (frictionless, k_n = 10 E_c), sides free, local damping 0.7, automatic timestep.
// Target >= 1.5e7 particle-steps/s per core.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdio>
#include <string>

#include "cutter_dem/benchmark/memory_use.hpp"
#include "cutter_dem/genesis/genesis.hpp"
#include "cutter_dem/genesis/bond_specimen.hpp"

namespace {
using namespace drillsim::dem;

const Material& carthage_fine() {
  static const Material m = [] {
    Material v;  // Carthage limestone defaults
    v.radius_min = 0.2e-3;
    return v;
  }();
  return m;
}

World bonded_world() {
  const Material& m = carthage_fine();
  const double width = 0.05, height = 0.1;
  static const Specimen sp = cached_specimen(GenesisRecipe::of(m, width, height, 1e6));
  WorldSettings ws;
  ws.local_damping = 0.7;
  World w = make_bonded_world(sp, m, ws);
  Wall platen;
  platen.model.kn = 10 * m.contact_modulus;
  platen.model.stiffness_ratio = m.contact_stiffness_ratio;
  platen.motion = WallMotion::Velocity;
  // where the genesis box had its floor and lid, 50% wider than the specimen
  platen.ax = -0.25 * width; platen.bx = 1.25 * width;
  platen.ay = platen.by = 0.0;
  platen.vy = 0.05;
  w.add_wall(platen);
  platen.ay = platen.by = height;
  platen.vy = -0.05;
  w.add_wall(platen);
  return w;
}

void BM_BondedCompression(benchmark::State& state) {
  static const std::size_t rss0 = current_rss_bytes();  // before the first specimen is loaded
  omp_set_num_threads(static_cast<int>(state.range(0)));
  World w = bonded_world();
  w.run(300);  // first rebuilds, platen contact
  const StageTimes before = w.stage_times();
  for (auto _ : state) w.run(200);
  const double n = static_cast<double>(w.particles().size());
  // Where the timed steps went (World::stage_times): the serial stages' share of the step, and on two or more
  // threads the parallel stages' wall time less the threads' mean busy time (the waits for the slower thread),
  // as shares of the timed steps' stage time (bench/dem/thread_scaling.py reads them).
  const StageTimes& after = w.stage_times();
  double total = 0, serial = 0, parallel = 0;
  for (int k = 0; k < StageTimes::count; ++k) total += after.seconds[k] - before.seconds[k];
  serial = (after.seconds[0] - before.seconds[0]) + (after.seconds[3] - before.seconds[3]);
  parallel = total - serial;
  state.counters["stage_serial_share"] = total > 0 ? serial / total : 0.0;
  if (after.thread_busy.size() > 1) {
    double busy_sum = 0;
    const int threads = static_cast<int>(state.range(0));
    for (int t = 0; t < threads; ++t) {
      const auto& a = after.thread_busy[static_cast<std::size_t>(t)];
      const double b0 = t < static_cast<int>(before.thread_busy.size())
                            ? before.thread_busy[static_cast<std::size_t>(t)][0] + before.thread_busy[static_cast<std::size_t>(t)][1]
                            : 0.0;
      const double busy = a[0] + a[1] - b0;
      busy_sum += busy;
      state.counters["thread_busy_s_" + std::to_string(t)] = busy;
    }
    state.counters["stage_wait_share"] = total > 0 ? (parallel - busy_sum / threads) / total : 0.0;
  }
  state.counters["particles"] = n;
  state.counters["bonds_per_particle"] = static_cast<double>(w.bond_count()) / n;
  state.counters["contacts_per_particle"] = static_cast<double>(w.contact_count()) / n;
  state.counters["near_pairs_per_particle"] = static_cast<double>(w.verlet_pair_count()) / n;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * 200.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes_per_particle"] = static_cast<double>(w.memory_bytes()) / n;
  // the whole process above its start (specimen, world, benchmark), the largest it has been so far
  const std::size_t peak = peak_rss_bytes();
  state.counters["peak_rss_bytes_per_particle"] = static_cast<double>(peak - std::min(peak, rss0)) / n;
}
BENCHMARK(BM_BondedCompression)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Not a timing: the specimen's state after 300 + 2000 steps, as World::state_hash (label, hex), so that
// a change to the engine can show it gives the same bits (docs/benchmarks.md; decision 99).
void BM_BondedSpecimenStateHash(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    World w = bonded_world();
    w.run(300);
    w.run(2000);
    char hex[32];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(w.state_hash()));
    state.SetLabel(std::string("state_hash=") + hex + " broken=" + std::to_string(w.broken_bonds().size()));
  }
}
BENCHMARK(BM_BondedSpecimenStateHash)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
