// Speed of the bit model (targets from issue 5, figures in docs/benchmarks.md, "Bit model"):
//   one operating point of a 100-cutter bit     < 50 µs
//   its settled distribution                     < 2 ms
//   a 1000-point WOB x RPM response surface      < 1 s
// on the synthetic Carthage table shipped in tables/ (the table's size, not its values, sets the cost).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "bit_model/bit_layout_config.hpp"
#include "bit_model/bit_model.hpp"
#include "bit_model/layout_generator.hpp"
#include "bit_model/response_surface.hpp"
#include "bit_model/settled_share.hpp"
#include "bit_model/stability.hpp"
#include "core/grid_config.hpp"

using namespace drillsim;
using namespace drillsim::bit;

namespace {
SurrogateTable shipped_table() {
  return SurrogateTable::read(std::filesystem::path(DRILLSIM_SOURCE_DIR) / "tables" / "synthetic_carthage.h5");
}

// A 100-cutter 12.25 in bit: 8 blades of 13 mm cutters in spiral order.
BitLayout hundred_cutters() {
  LayoutGeneratorParams p;
  p.name = "100 cutters";
  p.bit_radius = 0.5 * 12.25 * 0.0254;
  p.blades = 8;
  p.cutter_diameter = 13e-3;
  p.cutter_count = 100;
  p.blade_curvature = 2.0;
  return generate_layout(p);
}

BitModel make_model(std::size_t rings, InterpolationScheme scheme) {
  BitModelOptions o;
  o.rings = rings;
  o.scheme = scheme;
  std::vector<TableSpec> t;
  t.push_back({shipped_table(), std::nullopt});
  return BitModel(hundred_cutters(), std::move(t), o);
}

// One operating point (as-loaded share, ROP/TOB/MSE and the stability figures). Arg 0: rings K;
// arg 1: 0 multilinear, 1 monotone cubic; arg 2: 1 = a new BHP every call (table slices rebuilt),
// 0 = new WOB and RPM at a fixed BHP (the usual sweep).
void BM_OperatingPoint(benchmark::State& st) {
  BitModel m = make_model(static_cast<std::size_t>(st.range(0)),
                          st.range(1) ? InterpolationScheme::monotone_cubic : InterpolationScheme::multilinear);
  BitState s;
  double wob = 80e3, rpm = 120, bhp = 20e6;
  std::size_t i = 0;
  for (auto _ : st) {
    ++i;
    wob = 80e3 + (i % 7) * 1e3;
    rpm = 100 + (i % 5);
    if (st.range(2)) bhp = 20e6 + (i % 3) * 1e5;
    const OperatingPoint op{wob, rpm, bhp};
    m.evaluate(op, m.as_loaded_forces(wob), s);
    const StabilityReport r = assess_stability(m, s, wob);
    benchmark::DoNotOptimize(r.ring_rop_cv);
  }
  st.counters["cutters"] = static_cast<double>(m.cutter_count());
  st.counters["lookups"] = static_cast<double>(s.counts.queries);
}
BENCHMARK(BM_OperatingPoint)
    ->Args({150, 0, 0})
    ->Args({150, 0, 1})
    ->Args({150, 1, 0})
    ->Args({50, 0, 0})
    ->Args({600, 0, 0})
    ->Unit(benchmark::kMicrosecond);

// The settled share from the as-loaded one (cold start), at a fixed operating point.
void BM_SettledShare(benchmark::State& st) {
  BitModel m = make_model(static_cast<std::size_t>(st.range(0)), InterpolationScheme::multilinear);
  const OperatingPoint op{80e3, 120, 20e6};
  SettleResult r;
  for (auto _ : st) {
    r = settle_forces(m, op);
    benchmark::DoNotOptimize(r.objective);
  }
  st.counters["gn_iterations"] = r.iterations;
  st.counters["active_set_steps"] = static_cast<double>(r.active_set_steps);
  st.counters["evaluations"] = static_cast<double>(r.evaluations);
  st.counters["unloaded"] = static_cast<double>(r.cutters_unloaded);
}
BENCHMARK(BM_SettledShare)->Arg(150)->Arg(50)->Unit(benchmark::kMillisecond);

// A 40 x 25 WOB x RPM response surface (1000 points) at one BHP, as-loaded share.
void BM_ResponseSurface1000(benchmark::State& st) {
  BitModel m = make_model(150, InterpolationScheme::multilinear);
  ResponseGridSpec spec;
  spec.wob = make_grid(0, 250e3, 40, false);
  spec.rpm = make_grid(0, 240, 25, false);
  spec.bhp = {20e6};
  spec.settled = st.range(0) != 0;
  for (auto _ : st) {
    const ResponseSurface rs = ResponseSurface::build(m, spec);
    benchmark::DoNotOptimize(rs.rop_grid().data());
  }
}
BENCHMARK(BM_ResponseSurface1000)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

namespace {
// The ring-count and interpolation knobs on the fidelity reference case (design/fidelity.md: a `bit`
// case of the 8.5 in bit): ROP, TOB and the settled ROP against the finest setting (K = 4800, cubic),
// with the cost in the benchmark's time column.
BitLayout reference_layout() {
  const Config c = Config::load(std::filesystem::path(DRILLSIM_SOURCE_DIR) / "configs/bits/pdc_8.5in_6blade.yaml");
  return read_bit_layout(c);
}
struct Figures {
  double rop, tob, settled_rop;
};
BitModel reference_model(std::size_t K, InterpolationScheme scheme) {
  BitModelOptions o;
  o.rings = K;
  o.scheme = scheme;
  std::vector<TableSpec> t;
  t.push_back({shipped_table(), std::nullopt});
  return BitModel(reference_layout(), std::move(t), o);
}
Figures reference_figures(BitModel& m) {
  const OperatingPoint op{60e3, 120, 20e6};
  const BitState s = m.evaluate(op, m.as_loaded_forces(op.wob));
  const SettleResult r = settle_forces(m, op);
  const BitState ss = m.evaluate(op, r.forces);
  return {s.rop, s.tob, ss.rop};
}
// Time: one as-loaded evaluation plus one settled solve and its evaluation.
void BM_RingFidelity(benchmark::State& st) {
  static const Figures finest = [] {
    BitModel m = reference_model(4800, InterpolationScheme::monotone_cubic);
    return reference_figures(m);
  }();
  BitModel m = reference_model(static_cast<std::size_t>(st.range(0)),
                               st.range(1) ? InterpolationScheme::monotone_cubic : InterpolationScheme::multilinear);
  Figures f{};
  for (auto _ : st) {
    f = reference_figures(m);
    benchmark::ClobberMemory();
  }
  st.counters["rop_m_per_h"] = f.rop * 3600;
  st.counters["rop_err_pct"] = 100 * std::abs(f.rop / finest.rop - 1);
  st.counters["tob_err_pct"] = 100 * std::abs(f.tob / finest.tob - 1);
  st.counters["settled_rop_err_pct"] = 100 * std::abs(f.settled_rop / finest.settled_rop - 1);
}
BENCHMARK(BM_RingFidelity)
    ->Args({25, 0})
    ->Args({50, 0})
    ->Args({150, 0})
    ->Args({600, 0})
    ->Args({2400, 0})
    ->Args({50, 1})
    ->Args({150, 1})
    ->Args({600, 1})
    ->Unit(benchmark::kMillisecond);
}  // namespace
