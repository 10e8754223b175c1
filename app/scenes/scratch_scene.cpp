// scene: scratch — a sweep of scratch cuts (loading.control: depth) over depths of cut, and the
// ductile plateau and transition depth found in it (cutter_dem/scratch/, docs/scratch.md).
// Writes scratch_sweep.csv (one row per depth, ascending), results.h5 (the per-depth figures as
// datasets, the failed cases' reasons) and the summary; app/plots/scratch.py draws ε and ζ against d.
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "app/scenes/scene_factories.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/hdf5_io.hpp"
#include "core/progress.hpp"
#include "cutter_dem/scratch/scratch_analysis.hpp"
#include "cutter_dem/scratch/scratch_sweep_config.hpp"

namespace drillsim::app {
namespace {
namespace sc = dem::scratch;

/// The per-depth columns of scratch_sweep.csv and results.h5 (name, value of a case).
struct Column {
  const char* name;
  double (*value)(const sc::ScratchCase&);
};
const Column kColumns[] = {
    {"depth_m", [](const sc::ScratchCase& c) { return c.depth_m; }},
    {"specific_energy_Pa", [](const sc::ScratchCase& c) { return c.figures.specific_energy_Pa; }},
    {"specific_energy_stderr_Pa", [](const sc::ScratchCase& c) { return c.figures.specific_energy_stderr_Pa; }},
    {"drag_ratio", [](const sc::ScratchCase& c) { return c.figures.drag_ratio; }},
    {"mean_horizontal_force_N_per_m", [](const sc::ScratchCase& c) { return c.figures.mean_horizontal_force_N_per_m; }},
    {"mean_vertical_force_N_per_m", [](const sc::ScratchCase& c) { return c.figures.mean_vertical_force_N_per_m; }},
};

std::vector<double> column(const std::vector<sc::ScratchCase>& cases, double (*f)(const sc::ScratchCase&)) {
  std::vector<double> v;
  for (const auto& c : cases) v.push_back(f(c));
  return v;
}

void write_csv(const std::filesystem::path& file, const std::vector<sc::ScratchCase>& cases) {
  std::string t;
  for (std::size_t k = 0; k < std::size(kColumns); ++k) t += fmt::format("{}{}", k ? "," : "", kColumns[k].name);
  t += "\n";
  for (const auto& c : cases) {
    for (std::size_t k = 0; k < std::size(kColumns); ++k) {
      const double v = kColumns[k].value(c);
      if (k) t += ',';
      t += std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string("nan");
    }
    t += "\n";
  }
  write_text_atomically(file, t);
}

class ScratchScene : public Scene {
 public:
  ScratchScene(sc::ScratchSweepSetup s, std::string yaml) : s_(std::move(s)), yaml_(std::move(yaml)) {}

  std::string describe() const override {
    const auto& b = s_.base;
    return fmt::format("scratch sweep of {} (R_min {:.3g} mm): {} depths of cut {:.3g} to {:.3g} mm, speed {} m/s, "
                       "pressure {} Pa, cases one per thread",
                       b.material.name, b.material.radius_min * 1e3, s_.depths.size(), s_.depths.front() * 1e3,
                       s_.depths.back() * 1e3, b.speed.describe(), b.bhp.describe());
  }

  void run(const RunContext& ctx, Summary& summary) override {
    if (ctx.process != 0) return;  // the sweep is not shared among MPI processes: the first runs it all
    const auto t0 = std::chrono::steady_clock::now();
    Progress progress("scratch sweep", static_cast<double>(s_.depths.size()), "cases");
    const std::vector<sc::ScratchCase> cases = sc::run_scratch_sweep(
        s_, ctx.threads, [&](std::size_t done, std::size_t) { progress.update(static_cast<double>(done)); });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::size_t failed = 0;
    for (const auto& c : cases) failed += c.ok ? 0 : 1;
    progress.finish(fmt::format("({} cases, {} failed)", cases.size(), failed));

    write_csv(ctx.out_dir / "scratch_sweep.csv", cases);
    // The analysis over the depths at or past analysis.min_depth that did not fail.
    std::vector<sc::ScratchPoint> pts;
    bool any_ok = false;
    for (const auto& c : cases) {
      if (c.depth_m < s_.analysis_min_depth) continue;
      pts.push_back({c.depth_m, c.figures.specific_energy_Pa, c.figures.specific_energy_stderr_Pa, c.figures.drag_ratio});
      any_ok = any_ok || c.ok;
    }
    sc::ScratchAnalysis a;
    const bool analysed = any_ok;
    if (analysed) a = sc::analyse_scratch(pts, s_.tolerance);
    const std::size_t left_out = cases.size() - pts.size();
    if (analysed && left_out > 0)
      a.notes += fmt::format(" ({} depth(s) below analysis.min_depth {:g} m left out)", left_out, s_.analysis_min_depth);

    h5::Writer w(ctx.out_dir / "results.h5");
    for (const Column& c : kColumns) w.write(std::string("/cases/") + c.name, column(cases, c.value));
    w.write("/cases/mean_horizontal_force_stderr_N_per_m",
            column(cases, [](const sc::ScratchCase& c) { return c.figures.mean_horizontal_force_stderr_N_per_m; }));
    w.write("/cases/mean_vertical_force_stderr_N_per_m",
            column(cases, [](const sc::ScratchCase& c) { return c.figures.mean_vertical_force_stderr_N_per_m; }));
    w.write("/cases/specimen_length_m", column(cases, [](const sc::ScratchCase& c) { return c.specimen_length_m; }));
    w.write("/cases/specimen_depth_m", column(cases, [](const sc::ScratchCase& c) { return c.specimen_depth_m; }));
    w.write("/cases/cut_length_m", column(cases, [](const sc::ScratchCase& c) { return c.cut_length_m; }));
    w.write("/cases/wall_seconds", column(cases, [](const sc::ScratchCase& c) { return c.wall_seconds; }));
    std::vector<std::int64_t> ok;
    std::vector<std::string> reasons;
    for (const auto& c : cases) {
      ok.push_back(c.ok ? 1 : 0);
      reasons.push_back(c.failure_reason);
    }
    w.write_int("/cases/ok", ok);
    w.write_strings("/cases/failure_reason", reasons);
    w.attribute("/", "radius_min_m", s_.base.material.radius_min);
    w.attribute("/", "ductile_specific_energy_Pa", analysed ? a.ductile_specific_energy_Pa : std::nan(""));
    w.attribute("/", "ductile_drag_ratio", analysed ? a.ductile_drag_ratio : std::nan(""));
    w.attribute("/", "transition_depth_m", analysed ? a.transition_depth_m : std::nan(""));
    w.attribute("/", "analysis_tolerance", s_.tolerance);
    w.attribute("/", "analysis_min_depth_m", s_.analysis_min_depth);
    w.attribute("/", "scene_yaml", yaml_);
    w.stamp_provenance();
    w.commit();

    summary.set("cases", cases.size());
    summary.set("cases_failed", failed);
    summary.set("radius_min_m", s_.base.material.radius_min);
    summary.set("analysis_tolerance", s_.tolerance);
    summary.set("analysis_min_depth_m", s_.analysis_min_depth);
    summary.set("ductile_specific_energy_Pa", analysed ? a.ductile_specific_energy_Pa : std::nan(""));
    summary.set("ductile_specific_energy_stderr_Pa", analysed ? a.ductile_specific_energy_stderr_Pa : std::nan(""));
    summary.set("ductile_drag_ratio", analysed ? a.ductile_drag_ratio : std::nan(""));
    summary.set("plateau_depths", analysed ? a.plateau_count : 0);
    summary.set("transition_depth_m", analysed ? a.transition_depth_m : std::nan(""));  // null: no transition
    // The same in grains: the model has no length but its grains', so its transition sits at a depth in grains
    // (decision 123; docs/cutting.md, "Depth of cut and grain size are one variable").
    summary.set("transition_depth_over_grain_radius",
                analysed ? a.transition_depth_m / s_.base.material.radius_min : std::nan(""));
    summary.set("brittle_exponent", analysed ? a.brittle_exponent : std::nan(""));
    summary.set("notes", analysed ? a.notes : std::string("every analysed case failed: no analysis"));
    for (const Column& c : kColumns) summary.set(std::string("cases_") + c.name, column(cases, c.value));
    std::string reasons_text;
    for (const auto& c : cases)
      if (!c.ok) reasons_text += fmt::format("{}d = {:g} m: {}", reasons_text.empty() ? "" : "; ", c.depth_m, c.failure_reason);
    if (!reasons_text.empty()) summary.set("failures", reasons_text);
    // Timing and throughput: the cases' own (particle-steps of a case / its time-stepping seconds,
    // mean over the cases, as the table sweep reports) and the sweep's (all particle-steps / wall).
    double cpu = 0, psteps = 0, pss = 0;
    std::size_t n = 0;
    for (const auto& c : cases) {
      cpu += c.wall_seconds;
      if (!c.ok) continue;
      psteps += static_cast<double>(c.particles) * static_cast<double>(c.steps);
      if (c.particle_steps_per_second > 0) { pss += c.particle_steps_per_second; ++n; }
    }
    summary.set("sweep_wall_seconds", wall);
    summary.set("cases_cpu_seconds", cpu);
    summary.set("particle_steps", psteps);
    summary.set("particle_steps_per_second", n ? pss / static_cast<double>(n) : 0.0);
    summary.set("sweep_particle_steps_per_second", wall > 0 ? psteps / wall : 0.0);
    if (failed > 0) inform(fmt::format("scratch: {} of {} case(s) failed (summary.json: failures)", failed, cases.size()), true);
  }

 private:
  sc::ScratchSweepSetup s_;
  std::string yaml_;
};

}  // namespace

std::unique_ptr<Scene> make_scratch_scene(const Config& root) {
  sc::ScratchSweepSetup s = sc::read_scratch_sweep(root);
  return std::make_unique<ScratchScene>(std::move(s), root.resolved_yaml_of_this());
}

}  // namespace drillsim::app
