#include "cutter_dem/sweep/table_sweep.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "cutter_dem/cutting/cut_run.hpp"
#include "cutter_dem/genesis/genesis.hpp"

namespace drillsim::dem {

std::string table_recipe(const TableSweepSetup& s) {
  std::string r = table_runs_recipe(s);
  if (s.from_scratches) {
    r += "table force axis, inverted from the scratches:";
    for (double f : s.forces) r += fmt::format(" {:.17g}", f);
    r += fmt::format("\nbelow the shallowest scratch: {}\n", to_string(s.below_shallowest));
  }
  return r;
}

std::string table_runs_recipe(const TableSweepSetup& s) {
  std::string r = "drillsim surrogate table recipe v1\n";
  if (s.from_scratches) r += "made from scratches (depth control)\n";
  r += cutting::cut_recipe(s.base);
  for (const auto& a : s.plan.axes) {
    r += fmt::format("axis {}:", a.name);
    for (double v : a.values) r += fmt::format(" {:.17g}", v);
    r += "\n";
  }
  r += fmt::format("realisations {}\nbase_seed {}\n", s.plan.realisations, s.plan.base_seed);
  // Only adaptive seeds add a line: the recipes (and hashes) of fixed-seed tables stay as they were.
  if (s.plan.adaptive.on())
    r += fmt::format("adaptive_seeds min {} relative_tolerance {:.17g}\n", s.plan.adaptive.min,
                     s.plan.adaptive.relative_tolerance);
  return r;
}

std::filesystem::path table_work_dir(const TableSweepSetup& s, const std::string& hash) {
  if (!s.work_dir.empty()) return s.work_dir;
  return s.output.parent_path() / fmt::format("{}.runs-{}", s.output.filename().string(), hash);
}

void prepare_table_specimens(const TableSweepSetup& s, int threads) {
  std::vector<int> all;
  for (int r = 0; r < (s.plan.adaptive.on() ? s.plan.adaptive.min : s.plan.realisations); ++r) all.push_back(r);
  prepare_table_specimens(s, all, threads);
}

void prepare_table_specimens(const TableSweepSetup& s, const std::vector<int>& realisations, int threads) {
  const int n = static_cast<int>(realisations.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, threads))
  for (int k = 0; k < n; ++k) {
    cutting::CutSetup probe = s.base;
    probe.material.seed = realisation_seed(s.plan, realisations[static_cast<std::size_t>(k)]);
    cached_specimen(cutting::specimen_recipe(probe));
  }
}

double expected_case_seconds(const TableSweepSetup& s, const SweepRun& run) {
  const cutting::CutSetup& b = s.base;
  double t = b.stop.duration > 0 ? b.stop.duration : 0.0;
  const double v = run.coords.size() > 1 ? run.coords[1] : 0.0;
  if (b.stop.cut_length > 0 && v > 0) t = t > 0 ? std::min(t, b.stop.cut_length / v) : b.stop.cut_length / v;
  return t + b.settle_time;
}

RunRecord run_table_case(const cutting::CutSetup& base, const SweepRun& run) {
  cutting::CutSetup s = base;
  if (base.control == cutting::CutControl::Depth)
    s.depth_of_cut = run.coords[0];  // a scratch table's run: its depth of cut
  else
    s.force = TimeProfile::constant(run.coords[0]);
  s.speed = TimeProfile::constant(run.coords[1]);
  s.bhp = TimeProfile::constant(run.coords.size() > 2 ? run.coords[2] : 0.0);
  s.material.seed = run.seed;
  s.threads = 1;  // the sweep runs one case per core
  s.snapshot_times.clear();
  s.validate();
  const cutting::CutResult res = cutting::run_cut(s);
  const cutting::CutFigures& f = res.figures;
  RunRecord rec;
  rec.mean_cut_depth_m = f.mean_cut_depth_m;
  rec.mean_cut_depth_stderr_m = f.mean_cut_depth_stderr_m;
  rec.mean_horizontal_force_N_per_m = f.mean_horizontal_force_N_per_m;
  rec.mean_horizontal_force_stderr_N_per_m = f.mean_horizontal_force_stderr_N_per_m;
  rec.mean_thrust_N_per_m = f.mean_thrust_N_per_m;
  rec.mean_thrust_stderr_N_per_m = f.mean_thrust_stderr_N_per_m;
  rec.cracks_tensile = f.cracks_tensile;
  rec.cracks_shear = f.cracks_shear;
  rec.particle_steps_per_second = res.particle_steps_per_second;
  return rec;
}

}  // namespace drillsim::dem
