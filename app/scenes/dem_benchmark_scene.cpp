// scene: dem_benchmark — the standard unbonded 2D problem, timed (cutter_dem/benchmark/).
#include <chrono>
#include <ctime>

#include <fmt/format.h>

#include "app/scenes/scene_factories.hpp"
#include "core/hdf5_io.hpp"
#include "core/progress.hpp"
#include "cutter_dem/benchmark/memory_use.hpp"
#include "cutter_dem/benchmark/standard_2d_config.hpp"

namespace drillsim::app {
namespace {

class DemBenchmarkScene : public Scene {
 public:
  explicit DemBenchmarkScene(dem::Standard2dRun r) : r_(std::move(r)) {}
  std::string describe() const override {
    return fmt::format("standard 2D DEM benchmark: {} steps from {}", r_.steps, r_.packing.filename().string());
  }
  void run(const RunContext& ctx, Summary& summary) override {
    const std::size_t rss0 = dem::current_rss_bytes();
    const std::vector<dem::Disk> disks = dem::read_disks(r_.packing);
    dem::World world = dem::make_standard_2d_world(disks, r_.parameters);
    world.prepare();
    Progress progress("standard 2D benchmark", static_cast<double>(r_.steps), "steps");
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const long block = 500;
    for (long done = 0; done < r_.steps;) {
      const long n = std::min(block, r_.steps - done);
      world.run(n);
      done += n;
      progress.update(static_cast<double>(done));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // CPU time of the process (all threads): on a shared, loaded machine the wall-clock rate
    // understates what one core does; with 1 thread this is the per-core figure.
    const double cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    progress.finish();
    const double np = static_cast<double>(world.particles().size());
    const std::size_t peak = dem::peak_rss_bytes();
    summary.set("particles", world.particles().size());
    summary.set("steps", r_.steps);
    summary.set("timestep_s", world.timestep());
    summary.set("critical_timestep_s", world.critical_timestep());
    summary.set("loop_seconds", seconds);
    summary.set("particle_steps_per_second", np * static_cast<double>(r_.steps) / seconds);
    summary.set("particle_steps_per_second_per_thread", np * static_cast<double>(r_.steps) / seconds / ctx.threads);
    summary.set("loop_cpu_seconds", cpu_seconds);
    summary.set("particle_steps_per_cpu_second", np * static_cast<double>(r_.steps) / cpu_seconds);
    summary.set("peak_rss_bytes", peak);
    summary.set("peak_rss_bytes_per_particle", static_cast<double>(peak - std::min(peak, rss0)) / np);
    summary.set("engine_bytes_per_particle", static_cast<double>(world.memory_bytes()) / np);
    summary.set("contacts", world.contact_count());
    summary.set("mean_coordination", 2.0 * static_cast<double>(world.contact_count()) / np);
    summary.set("verlet_pairs", world.verlet_pair_count());
    summary.set("neighbour_rebuilds", world.rebuild_count());
    summary.set("kinetic_energy_J_per_m", world.energy().kinetic);
    const auto& st = world.stage_times();
    for (int s = 0; s < dem::StageTimes::count; ++s)
      summary.set(fmt::format("stage_{}_seconds", dem::StageTimes::names[s]), st.seconds[s]);
    // Threaded runs: each thread's busy seconds in the two parallel stages (the rest of the stage it waited).
    for (std::size_t k = 0; k < st.thread_busy.size(); ++k) {
      summary.set(fmt::format("stage_forces_busy_seconds_thread_{}", k), st.thread_busy[k][0]);
      summary.set(fmt::format("stage_integrate_busy_seconds_thread_{}", k), st.thread_busy[k][1]);
    }

    h5::Writer out(ctx.out_dir / "results.h5");
    const dem::Particles& P = world.particles();
    out.write("/particles/x_m", P.x);
    out.write("/particles/y_m", P.y);
    out.write("/particles/radius_m", P.radius);
    out.attribute("/", "particle_steps_per_second", np * static_cast<double>(r_.steps) / seconds);
    out.stamp_provenance();
    out.commit();
  }

 private:
  dem::Standard2dRun r_;
};

}  // namespace

std::unique_ptr<Scene> make_dem_benchmark_scene(const Config& root) {
  return std::make_unique<DemBenchmarkScene>(dem::read_standard_2d_run(root));
}

}  // namespace drillsim::app
