#include "cutter_dem/sweep/table_assembly.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/hash.hpp"
#include "core/scratch_inversion.hpp"
#include "core/scratch_table.hpp"
#include "cutter_dem/code_version.hpp"
#include "cutter_dem/sweep/seed_rule.hpp"

namespace drillsim::dem {
namespace {

// One grid point of the runs' grid, its realisations averaged (the rule in the header).
struct PointMeans {
  bool pending = false;
  TableCase info;
  double depth = 0, depth_se = 0, horizontal = 0, horizontal_se = 0, thrust = 0, thrust_se = 0;
};

PointMeans point_means(const SweepPlan& plan, const RunStore& store, const std::vector<SweepRun>& runs, std::size_t p) {
  PointMeans out;
  const std::size_t R = static_cast<std::size_t>(plan.realisations);
  const PointSeeds used = point_seeds(plan, p, [&store](std::size_t i) { return store.load(i); });
  if (used.stop == SeedStop::pending) {
    out.pending = true;
    return out;
  }
  TableCase& info = out.info;
  if (plan.adaptive.on() && used.stop != SeedStop::failed) info.seed_stop = seed_stop_name(used.stop);
  std::vector<RunRecord> recs;
  std::string reasons;
  for (std::size_t s = 0; s < static_cast<std::size_t>(used.count); ++s) {
    const SweepRun& run = runs[p * R + s];
    info.seeds.push_back(run.seed);
    const auto rec = store.load(run.index);  // stored: the point is not pending
    info.wall_seconds += rec->wall_seconds;
    if (!rec->ok) {
      reasons += fmt::format("{}seed {}: {}", reasons.empty() ? "" : "; ", run.seed, rec->failure_reason);
      continue;
    }
    recs.push_back(*rec);
  }
  if (!reasons.empty()) {
    info.status = CaseStatus::failed;
    info.failure_reason = reasons;
    return out;
  }
  auto mean_and_se = [&](auto field, auto own_se) {
    std::vector<double> v;
    for (const auto& r : recs) v.push_back(field(r));
    const auto [m, se] = mean_and_standard_error(v);
    return std::pair<double, double>{m, recs.size() == 1 ? own_se(recs.front()) : se};
  };
  std::tie(out.depth, out.depth_se) = mean_and_se([](const RunRecord& r) { return r.mean_cut_depth_m; },
                                                  [](const RunRecord& r) { return r.mean_cut_depth_stderr_m; });
  std::tie(out.horizontal, out.horizontal_se) =
      mean_and_se([](const RunRecord& r) { return r.mean_horizontal_force_N_per_m; },
                  [](const RunRecord& r) { return r.mean_horizontal_force_stderr_N_per_m; });
  std::tie(out.thrust, out.thrust_se) = mean_and_se([](const RunRecord& r) { return r.mean_thrust_N_per_m; },
                                                    [](const RunRecord& r) { return r.mean_thrust_stderr_N_per_m; });
  double ct = 0, cs = 0;
  for (const auto& r : recs) {
    ct += static_cast<double>(r.cracks_tensile);
    cs += static_cast<double>(r.cracks_shear);
  }
  info.tensile_cracks = std::llround(ct / static_cast<double>(recs.size()));
  info.shear_cracks = std::llround(cs / static_cast<double>(recs.size()));
  info.status = CaseStatus::done;
  return out;
}

void stamp(SurrogateTable& table, const std::string& recipe) {
  table.recipe = recipe;
  table.recipe_hash = recipe_hash(recipe);
  table.code_version = std::string(cut_code_version());
}

}  // namespace

SurrogateTable assemble_table(const SweepPlan& plan, const RunStore& store, const std::string& recipe) {
  SurrogateTable table(plan.axes);
  stamp(table, recipe);
  const std::vector<SweepRun> runs = enumerate_runs(plan);
  for (std::size_t p = 0; p < plan.point_count(); ++p) {
    const PointMeans m = point_means(plan, store, runs, p);
    if (m.pending) continue;  // stays pending
    if (m.info.status == CaseStatus::failed)
      table.set_failed(p, m.info);
    else
      table.set_case(p, CaseValues{m.depth, m.depth_se, m.horizontal, m.horizontal_se}, m.info);
  }
  return table;
}

SurrogateTable assemble_scratch_table(const SweepPlan& plan, const std::vector<double>& forces, BelowShallowest below,
                                      const RunStore& store, const std::string& recipe) {
  // The table: the force axis, then the runs' axes after depth.
  std::vector<TableAxis> axes{{table_axis::force, forces}};
  axes.insert(axes.end(), plan.axes.begin() + 1, plan.axes.end());
  SurrogateTable table(axes);
  stamp(table, recipe);
  const std::vector<SweepRun> runs = enumerate_runs(plan);
  const std::size_t nd = plan.axes[0].size();
  const std::size_t columns = plan.point_count() / nd;  // the points of the axes after depth
  const std::size_t nf = forces.size();
  ScratchSource src;
  src.depth_m = plan.axes[0].values;
  const double nan = std::nan("");
  src.thrust_N_per_m.assign(plan.point_count(), nan);
  src.thrust_std_N_per_m.assign(plan.point_count(), nan);
  src.horizontal_force_N_per_m.assign(plan.point_count(), nan);
  src.horizontal_force_std_N_per_m.assign(plan.point_count(), nan);
  std::vector<std::string> failures(columns);
  for (std::size_t c = 0; c < columns; ++c) {
    // Row-major over [depth, rest]: point (i, c) is i * columns + c.
    TableCase column;  // the column's account: seeds, cost, what failed or is pending
    bool pending = false;
    for (std::size_t i = 0; i < nd; ++i) {
      const std::size_t p = i * columns + c;
      const PointMeans m = point_means(plan, store, runs, p);
      if (m.pending) {
        pending = true;
        continue;
      }
      column.wall_seconds += m.info.wall_seconds;
      if (column.seeds.empty()) column.seeds = m.info.seeds;
      column.seed_stop = m.info.seed_stop;
      if (m.info.status == CaseStatus::failed) {
        // Left out of the column's inversion (NaN in the source), named in its cases' notes.
        failures[c] += fmt::format("{}scratch at d = {:g} m failed ({})", failures[c].empty() ? "" : "; ",
                                   plan.axes[0].values[i], m.info.failure_reason);
        continue;
      }
      src.thrust_N_per_m[p] = m.thrust;
      src.thrust_std_N_per_m[p] = m.thrust_se;
      src.horizontal_force_N_per_m[p] = m.horizontal;
      src.horizontal_force_std_N_per_m[p] = m.horizontal_se;
    }
    if (pending) continue;  // the column's forces stay pending until every scratch is in
    // The column's account on each of its cases; invert_scratch_columns sets their values.
    column.status = CaseStatus::failed;
    for (std::size_t j = 0; j < nf; ++j) table.set_failed(j * columns + c, column);
  }
  table.scratch_source = std::move(src);
  invert_scratch_columns(table, below, failures);
  return table;
}


}  // namespace drillsim::dem
