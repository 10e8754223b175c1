#include "cutter_dem/scratch/scratch_sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>

#include "core/error.hpp"
#include "cutter_dem/cutting/cut_run.hpp"
#include "cutter_dem/genesis/genesis.hpp"

namespace drillsim::dem::scratch {

cutting::CutSetup scratch_case(const ScratchSweepSetup& s, double d) {
  cutting::CutSetup c = s.base;
  const double r_max = c.material.radius_min * c.material.radius_ratio;
  const ScratchSizing& z = s.sizing;
  const double scale = std::max(d, c.cutter.length);
  const double cut_length = (z.entry_lengths + z.steady_lengths) * scale;
  const double depth_min = z.depth_min > 0 ? z.depth_min : 20.0 * r_max;
  c.control = cutting::CutControl::Depth;
  c.depth_of_cut = d;
  c.specimen.depth = std::max(depth_min, z.depth_factor * d);
  c.specimen.length = c.start_offset + cutting::cutter_front_reach(c.cutter) + cut_length + 6.0 * r_max;
  c.stop.duration = 0.0;
  c.stop.cut_length = cut_length;
  c.snapshot_times.clear();
  c.threads = 1;  // one case per core
  return c;
}

namespace {

ScratchCase run_case(const ScratchSweepSetup& s, double d) {
  const auto t0 = std::chrono::steady_clock::now();
  const cutting::CutSetup c = scratch_case(s, d);
  ScratchCase out;
  out.depth_m = d;
  out.specimen_length_m = c.specimen.length;
  out.specimen_depth_m = c.specimen.depth;
  out.cut_length_m = c.stop.cut_length;
  try {
    bool reused = false;
    const Specimen sp = cached_specimen(cutting::specimen_recipe(c), &reused);
    out.specimen_reused = reused;
    const cutting::CutResult r = cutting::run_cut(c, sp);
    out.ok = true;
    out.figures = r.figures;
    out.particles = r.particles;
    out.steps = r.steps;
    out.loop_seconds = r.loop_seconds;
    out.particle_steps_per_second = r.particle_steps_per_second;
  } catch (const SimulationError& e) {
    out.ok = false;
    out.failure_reason = e.what();
    const double nan = std::nan("");
    cutting::CutFigures& f = out.figures;
    f.depth_of_cut_m = d;
    f.specific_energy_Pa = f.specific_energy_stderr_Pa = f.drag_ratio = nan;
    f.mean_horizontal_force_N_per_m = f.mean_horizontal_force_stderr_N_per_m = nan;
    f.mean_vertical_force_N_per_m = f.mean_vertical_force_stderr_N_per_m = nan;
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

std::vector<ScratchCase> run_scratch_sweep(const ScratchSweepSetup& s, int threads,
                                           const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::size_t n = s.depths.size();
  std::vector<ScratchCase> cases(n);
  std::atomic<std::size_t> done{0};
  std::exception_ptr fatal;
  std::mutex mutex;
  omp_set_max_active_levels(1);  // each cut runs single-threaded inside its case
  // Depths up to D_min / depth_factor share one specimen: make each distinct one once, first, so two
  // threads never make the same specimen at the same time.
  std::vector<GenesisRecipe> recipes;
  std::vector<std::string> seen;
  for (double d : s.depths) {
    const GenesisRecipe r = cutting::specimen_recipe(scratch_case(s, d));
    if (std::find(seen.begin(), seen.end(), r.text()) != seen.end()) continue;
    seen.push_back(r.text());
    recipes.push_back(r);
  }
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, threads))
  for (std::size_t k = 0; k < recipes.size(); ++k) cached_specimen(recipes[k]);
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, threads))
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n - 1 - k;  // deepest (largest specimen) first, so a big case does not come last
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (fatal) continue;
    }
    try {
      cases[i] = run_case(s, s.depths[i]);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!fatal) fatal = std::current_exception();
      continue;
    }
    const std::size_t m = ++done;
    if (progress) {
      std::lock_guard<std::mutex> lock(mutex);
      progress(m, n);
    }
  }
  if (fatal) std::rethrow_exception(fatal);
  return cases;
}

}  // namespace drillsim::dem::scratch
