// A bonded specimen of 20,000 grains under compression: the settled packing of the standard
// problem (bench/data/settled_xyr.txt.gz, R 0.5–0.83 mm) with Carthage limestone's contact and
// parallel-bond parameters on every touching pair, pressed by a top platen at 0.05 m/s onto the
// floor, local damping 0.7, automatic timestep. Target >= 1.5e7 particle-steps/s per core.
// (A genesis specimen of the same size takes tens of minutes to make on the 2-core box; the cost
// per step depends on grains, bonds and contacts per grain, which this packing has: ~3 of each.)
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "cutter_dem/benchmark/standard_2d.hpp"
#include "cutter_dem/engine/bond_law.hpp"
#include "cutter_dem/material/bond_specimen.hpp"

namespace {
using namespace drillsim::dem;

World bonded_world() {
  static const std::vector<Disk> disks = read_disks(DRILLSIM_SOURCE_DIR "/bench/data/settled_xyr.txt.gz");
  const Material m;  // Carthage limestone defaults
  WorldSettings ws;
  ws.local_damping = 0.7;
  ws.gravity_y = -9.81;
  World w(ws);
  w.set_contact_model(contact_model_of(m));
  double top = 0;
  for (const Disk& d : disks) {
    w.add_particle(d.x, d.y, d.r, m.bulk_density / 0.84);
    top = std::max(top, d.y + d.r);
  }
  w.prepare();
  const Particles& P = w.particles();
  std::vector<std::pair<ParticleId, ParticleId>> touching;
  for (const PairKey k : w.verlet_pair_keys()) {
    const auto a = static_cast<ParticleId>(k >> 32), b = static_cast<ParticleId>(k & 0xffffffffu);
    const auto i = w.index_of(a), j = w.index_of(b);
    const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], gap = std::hypot(dx, dy) - P.radius[i] - P.radius[j];
    if (gap < 1e-3 * P.radius[i]) touching.emplace_back(a, b);
  }
  for (auto [a, b] : touching)
    w.add_bond(a, b, make_bond_properties(P.radius[w.index_of(a)], P.radius[w.index_of(b)], m.bond_modulus,
                                          m.bond_stiffness_ratio, 1.0, m.tensile_strength_mean, m.shear_strength_mean,
                                          0.0));
  Wall wall;
  wall.model.kn = 10 * m.contact_modulus;
  wall.ax = -0.01; wall.bx = 0.31; wall.ay = wall.by = 0.0;
  w.add_wall(wall);  // floor
  wall.motion = WallMotion::Velocity;
  wall.ay = wall.by = top; wall.vy = -0.05;
  w.add_wall(wall);  // platen
  return w;
}

void BM_BondedCompression(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  World w = bonded_world();
  w.run(300);  // first rebuilds, platen contact
  for (auto _ : state) w.run(200);
  const double n = static_cast<double>(w.particles().size());
  state.counters["particles"] = n;
  state.counters["bonds_per_particle"] = static_cast<double>(w.bond_count()) / n;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * 200.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes_per_particle"] = static_cast<double>(w.memory_bytes()) / n;
}
BENCHMARK(BM_BondedCompression)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
