#include "cutter_dem/scratch/scratch_sweep_config.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/grid_config.hpp"
#include "cutter_dem/cutting/cut_config.hpp"

namespace drillsim::dem::scratch {

namespace {

/// `depths`: a list of lengths (strictly increasing) or {min, max, count} spaced evenly in log d.
std::vector<double> read_depths(const Config& root) {
  if (root.kind("depths") == "map") {
    const Config r = root.child("depths");
    const double lo = r.quantity("min", Quantity::Length, std::nullopt, Bounds::positive());
    const double hi = r.quantity("max", Quantity::Length, std::nullopt, Bounds::positive());
    const long count = r.integer("count", std::nullopt, Bounds::closed(1, 100));
    if (count > 1 && !(hi > lo)) r.fail("max", fmt::format("must be above depths.min ({:g} m)", lo));
    if (count == 1 && hi != lo) r.fail("count", "one depth needs min = max");
    return make_grid(lo, hi, static_cast<int>(count), true);
  }
  const std::vector<double> d = root.quantity_list("depths", Quantity::Length, std::nullopt, Bounds::positive());
  if (d.empty()) root.fail("depths", "needs at least one depth of cut");
  for (std::size_t i = 1; i < d.size(); ++i)
    if (!(d[i] > d[i - 1])) root.fail("depths", fmt::format("the depths must be strictly increasing (entry {})", i + 1));
  return d;
}

}  // namespace

ScratchSweepSetup read_scratch_sweep(const Config& root) {
  ScratchSweepSetup s;
  const Config cut = root.child_or_include("cut");
  if (cut.has("scene")) {
    const std::string kind = cut.string("scene");
    if (kind != "cut") cut.fail("scene", fmt::format("the base of a scratch sweep must be a cut scene, not '{}'", kind));
  }
  // What the sweep sizes per case may not be given (it would be silently replaced).
  for (const char* key : {"stop", "output"})
    if (cut.has(key)) cut.fail(key, "the scratch sweep sizes each case's cut (sizing.*) and writes no snapshots; "
                                    "remove this key");
  if (cut.kind("specimen") == "map") {
    const Config sp = cut.child("specimen");
    for (const char* key : {"length", "depth"})
      if (sp.has(key)) sp.fail(key, "the scratch sweep sizes the specimen to each depth (sizing.*); remove this key");
  }
  cutting::CutReadOptions opt;
  opt.depth_set_by_caller = true;
  s.base = cutting::read_cut_setup(cut, opt);

  s.depths = read_depths(root);
  const Config z = root.child_or_empty("sizing");
  s.sizing.depth_min = z.quantity("depth_min", Quantity::Length, 0.0, Bounds::non_negative());  // 0: 20 R_max
  s.sizing.depth_factor = z.number("depth_factor", s.sizing.depth_factor, Bounds::at_least(1.0));
  s.sizing.entry_lengths = z.number("entry_lengths", s.sizing.entry_lengths, Bounds::non_negative());
  s.sizing.steady_lengths = z.number("steady_lengths", s.sizing.steady_lengths, Bounds::positive());
  const Config an = root.child_or_empty("analysis");
  s.tolerance = an.number("tolerance", s.tolerance, Bounds::open_fraction());
  s.analysis_min_depth = an.quantity("min_depth", Quantity::Length, 0.0, Bounds::non_negative());
  if (s.analysis_min_depth > s.depths.back())
    an.fail("min_depth", fmt::format("leaves no depth to analyse (the deepest is {:g} mm)", s.depths.back() * 1e3));

  // Every case must be a cut the DEM can run: check them all now, before any work.
  for (double d : s.depths) {
    try {
      scratch_case(s, d).validate();
    } catch (const InputError& e) {
      root.fail("depths", fmt::format("the depth of cut {:g} mm cannot be run: {}", d * 1e3, e.what()));
    }
  }
  return s;
}

}  // namespace drillsim::dem::scratch
