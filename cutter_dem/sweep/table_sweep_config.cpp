#include "cutter_dem/sweep/table_sweep_config.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/grid_config.hpp"
#include "cutter_dem/cutting/cut_config.hpp"

namespace drillsim::dem {

TableSweepSetup read_table_sweep(const Config& root) {
  TableSweepSetup s;
  s.output = root.path("output", false);
  if (s.output.extension() != ".h5") root.fail("output", "the table file must end in .h5");
  const Config cut = root.child_or_include("cut");
  if (cut.has("scene")) {
    const std::string kind = cut.string("scene");
    if (kind != "cut") cut.fail("scene", fmt::format("the base of a table must be a cut scene, not '{}'", kind));
  }
  // The grid first: an auto-sized specimen (specimen.size: auto) is sized for its largest F and V.
  const Config grid = root.child("grid");
  // grid.depth: a table made from scratches (decision 102): the runs are scratches at these depths,
  // and grid.force is the table's force axis, each column inverted (scratch_inversion.hpp).
  s.from_scratches = grid.has("depth");
  // Its force axis costs no run there, so `points` may be a preset (decision 114; docs/fidelity.md).
  const GridPointPresets force_presets = scratch_force_point_presets();
  const std::vector<double> forces = read_grid(grid, "force", Quantity::ForcePerLength, Bounds::positive(), 1.0, false,
                                               s.from_scratches ? &force_presets : nullptr);
  if (s.from_scratches) {
    s.forces = forces;
    s.plan.axes.push_back({scratch_depth_axis, read_grid(grid, "depth", Quantity::Length, Bounds::positive())});
  } else {
    s.plan.axes.push_back({table_axis::force, forces});
  }
  s.plan.axes.push_back({table_axis::speed, read_grid(grid, "speed", Quantity::Speed, Bounds::positive())});
  cutting::CutReadOptions options;
  options.size_for_force = forces.back();
  options.size_for_speed = s.plan.axes[1].max();
  options.depth_set_by_caller = s.from_scratches;
  options.depth_set_by = "a table made from scratches (grid.depth) sets the control and the depth of every run";
  s.base = cutting::read_cut_setup(cut, options);
  s.plan.axes.push_back({table_axis::bhp, grid.has("bhp")
                                              ? read_grid(grid, "bhp", Quantity::Pressure, Bounds::non_negative())
                                              : std::vector<double>{0.0}});
  // Every grid point must be a cut the DEM can run: check the extremes now, before any work.
  for (double f : {s.plan.axes[0].min(), s.plan.axes[0].max()}) {
    cutting::CutSetup probe = s.base;
    probe.speed = TimeProfile::constant(s.plan.axes[1].min());
    probe.bhp = TimeProfile::constant(s.plan.axes[2].max());
    if (s.from_scratches) {
      probe.depth_of_cut = f;
      try {
        probe.validate();
      } catch (const InputError& e) {
        grid.fail("depth", fmt::format("the scratch at d = {:g} m cannot be run: {}", f, e.what()));
      }
      continue;
    }
    probe.force = TimeProfile::constant(f);
    try {
      probe.validate();
    } catch (const InputError& e) {
      grid.fail("force", fmt::format("the grid point F = {:g} N/m cannot be run: {}", f, e.what()));
    }
  }
  if (root.kind("realisations") == "map") {
    // Adaptive seeds (docs/fidelity.md, "Seeds per case"): from `min` up to `max` per point, until
    // the standard error over seeds of the mean depth and of the mean F_h is below the tolerance.
    const Config rs = root.child("realisations");
    const int max = static_cast<int>(rs.integer("max", std::nullopt, Bounds::closed(2, 1000)));
    s.plan.adaptive.min = static_cast<int>(rs.integer("min", 2, Bounds::closed(2, 1000)));
    if (s.plan.adaptive.min > max)
      rs.fail("min", fmt::format("min {} is above max {}: a point cannot run fewer seeds than its minimum",
                                 s.plan.adaptive.min, max));
    s.plan.adaptive.relative_tolerance = rs.number("relative_tolerance", std::nullopt, Bounds{0.0, 1.0, true, false});
    s.plan.realisations = max;
  } else {
    s.plan.realisations = static_cast<int>(root.integer("realisations", 1, Bounds::closed(1, 1000)));
  }
  s.plan.base_seed = static_cast<std::uint64_t>(root.integer("seed", 1, Bounds::non_negative()));
  if (root.has("work_dir")) s.work_dir = root.path("work_dir", false);
  if (root.has("inversion")) {
    const Config inv = root.child("inversion");
    if (!s.from_scratches)
      inv.fail("below_shallowest", "an inversion rule is for a table made from scratches (grid.depth); remove inversion");
    s.below_shallowest = inv.string("below_shallowest", "extend", {"extend", "origin"}) == "extend"
                             ? BelowShallowest::extend
                             : BelowShallowest::origin;
  }
  return s;
}

}  // namespace drillsim::dem
