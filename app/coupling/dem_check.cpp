#include "app/coupling/dem_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/hdf5_io.hpp"
#include "core/progress.hpp"
#include "core/table_interpolation.hpp"
#include "cutter_dem/cutting/cut_config.hpp"
#include "cutter_dem/cutting/cut_run.hpp"

namespace drillsim::app {
namespace fs = std::filesystem;

DemCheckSpec read_dem_check(const Config& c, std::size_t cutter_count) {
  DemCheckSpec s;
  for (double v : c.quantity_list("cutters", Quantity::Dimensionless)) {
    const long n = std::lround(v);
    if (n < 1 || static_cast<std::size_t>(n) > cutter_count || std::abs(v - static_cast<double>(n)) > 1e-9) {
      c.fail("cutters", fmt::format("{:g} is not a cutter of this bit (numbers 1 to {})", v, cutter_count));
    }
    s.cutters.push_back(n);
  }
  const Config cut = c.child_or_include("cut");
  if (cut.has("scene")) cut.string("scene", std::nullopt, {"cut"});
  s.base = dem::cutting::read_cut_setup(cut);
  s.window = c.quantity("window", Quantity::Time, 0.1, Bounds::positive());
  return s;
}

std::vector<DemCheckCutter> run_dem_check(const DemCheckSpec& spec, const drillstring::DrillResult& drill,
                                          const std::vector<double>& shares, const std::vector<double>& widths,
                                          const std::vector<double>& radii, double bhp, const SurrogateTable& table,
                                          int threads) {
  const auto& ser = drill.series;
  if (ser.size() < 2) throw SimulationError("dem check: the drill run produced no time series");
  const double t_end = ser.time.back();
  const double t0 = std::max(ser.time.front(), t_end - spec.window);
  std::size_t k0 = 0;
  while (k0 + 1 < ser.size() && ser.time[k0] < t0) ++k0;

  InterpolationOptions io;
  io.clamp = true;  // the profile may leave the table's range for moments; counted by the interpolator
  TableInterpolator interp(table, io);
  auto depth_at = [&](double f, double v) {
    std::map<std::string, double> q{{table_axis::force, f}, {table_axis::speed, v}};
    if (table.has_axis(table_axis::bhp)) q[table_axis::bhp] = bhp;
    return interp.at(q);
  };

  std::vector<DemCheckCutter> out(spec.cutters.size());
  for (std::size_t c = 0; c < spec.cutters.size(); ++c) {
    const std::size_t i = static_cast<std::size_t>(spec.cutters[c] - 1);
    DemCheckCutter& r = out[c];
    r.number = spec.cutters[c];
    double sf = 0, sv = 0, sd = 0, sh = 0;
    for (std::size_t k = k0; k < ser.size(); ++k) {
      const double f = shares[i] * std::max(0.0, ser.wob[k]) / widths[i];
      const double v = std::max(0.0, radii[i] * ser.bit_speed[k]);
      r.time_s.push_back(ser.time[k] - ser.time[k0]);
      r.force_N_per_m.push_back(f);
      r.speed_m_per_s.push_back(v);
      const CaseValues cv = depth_at(f, v);
      r.depth_profile_m.push_back(cv.cut_depth_m);
      sf += f;
      sv += v;
      sd += cv.cut_depth_m;
      sh += cv.horizontal_force_N_per_m;
    }
    const double n = static_cast<double>(r.time_s.size());
    r.mean_force_N_per_m = sf / n;
    r.mean_speed_m_per_s = sv / n;
    r.depth_quasi_static_m = sd / n;
    r.horizontal_force_quasi_static_N_per_m = sh / n;
    r.depth_static_m = depth_at(r.mean_force_N_per_m, r.mean_speed_m_per_s).cut_depth_m;
  }

  // The DEM runs, one per cutter, in parallel (each single-threaded: results do not depend on it).
  std::vector<std::string> errors(out.size());
  Progress progress("DEM check of named cutters", static_cast<double>(out.size()), "cutters");
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, threads))
  for (std::size_t c = 0; c < out.size(); ++c) {
    DemCheckCutter& r = out[c];
    dem::cutting::CutSetup s = spec.base;
    r.scratch = s.control == dem::cutting::CutControl::Depth;
    if (r.scratch) {  // held to the table's depth along the profile: the forces are the DEM's answer
      s.depth_profile = TimeProfile::tabulated(r.time_s, r.depth_profile_m,
                                               fmt::format("table depth along the drill run, cutter {}", r.number));
      s.depth_of_cut = s.depth_profile(0.0);
    } else {
      s.force = TimeProfile::tabulated(r.time_s, r.force_N_per_m, fmt::format("drill run, cutter {}", r.number));
    }
    s.speed = TimeProfile::tabulated(r.time_s, r.speed_m_per_s, fmt::format("drill run, cutter {}", r.number));
    s.bhp = TimeProfile::constant(bhp);
    s.stop.duration = r.time_s.back();
    s.stop.cut_length = 0;
    s.stop.stderr_tolerance = 0;
    s.snapshot_times.clear();
    s.threads = 1;
    const auto t0c = std::chrono::steady_clock::now();
    try {
      s.validate();
      const dem::cutting::CutResult res = dem::cutting::run_cut(s);
      r.depth_dem_m = res.figures.mean_cut_depth_m;
      r.depth_dem_stderr_m = res.figures.mean_cut_depth_stderr_m;
      r.horizontal_force_dem_N_per_m = res.figures.mean_horizontal_force_N_per_m;
      r.horizontal_force_dem_stderr_N_per_m = res.figures.mean_horizontal_force_stderr_N_per_m;
      r.thrust_dem_N_per_m = res.figures.mean_thrust_N_per_m;
      r.thrust_dem_stderr_N_per_m = res.figures.mean_thrust_stderr_N_per_m;
      r.applied_force_N_per_m = res.series.applied_force_N_per_m;
      r.dem_time_s = res.series.time_s;
      if (r.scratch)
        for (double y : res.series.tip_y_m) r.dem_held_depth_m.push_back(res.surface_y_m - y);
    } catch (const std::exception& e) {
      errors[c] = fmt::format("cutter {}: {}", r.number, e.what());
    }
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0c).count();
  }
  progress.finish();
  for (const auto& e : errors) {
    if (!e.empty()) throw SimulationError("dem check: " + e);
  }
  return out;
}

void write_dem_check(const fs::path& file, const std::vector<DemCheckCutter>& cutters) {
  h5::Writer w(file);
  w.stamp_provenance();
  std::vector<std::int64_t> numbers;
  for (const auto& r : cutters) {
    numbers.push_back(r.number);
    const std::string g = fmt::format("/cutter_{}", r.number);
    w.write(g + "/profile_time_s", r.time_s);
    w.write(g + "/profile_force_N_per_m", r.force_N_per_m);
    w.write(g + "/profile_speed_m_per_s", r.speed_m_per_s);
    w.write(g + "/dem_time_s", r.dem_time_s);
    w.write(g + "/dem_applied_force_N_per_m", r.applied_force_N_per_m);
    w.attribute(g, "depth_static_m", r.depth_static_m);
    w.attribute(g, "depth_quasi_static_m", r.depth_quasi_static_m);
    w.attribute(g, "depth_dem_m", r.depth_dem_m);
    w.attribute(g, "depth_dem_stderr_m", r.depth_dem_stderr_m);
    w.attribute(g, "horizontal_force_quasi_static_N_per_m", r.horizontal_force_quasi_static_N_per_m);
    w.attribute(g, "horizontal_force_dem_N_per_m", r.horizontal_force_dem_N_per_m);
    if (r.scratch) {
      w.write(g + "/profile_depth_m", r.depth_profile_m);
      w.write(g + "/dem_held_depth_m", r.dem_held_depth_m);
      w.attribute(g, "thrust_dem_N_per_m", r.thrust_dem_N_per_m);
    }
  }
  w.write_int("/cutters", numbers);
  w.commit();
}

void summarise_dem_check(Summary& s, const std::vector<DemCheckCutter>& cutters) {
  s.set("dem_check_cutters", cutters.size());
  for (const auto& r : cutters) {
    const std::string p = fmt::format("dem_check_cutter{}_", r.number);
    s.set(p + "mean_force_N_per_m", r.mean_force_N_per_m);
    s.set(p + "mean_speed_m_per_s", r.mean_speed_m_per_s);
    s.set(p + "depth_static_m", r.depth_static_m);
    s.set(p + "depth_quasi_static_m", r.depth_quasi_static_m);
    s.set(p + "depth_dem_m", r.depth_dem_m);
    s.set(p + "depth_dem_stderr_m", r.depth_dem_stderr_m);
    s.set(p + "dem_minus_quasi_static_fraction",
          r.depth_quasi_static_m > 0 ? (r.depth_dem_m - r.depth_quasi_static_m) / r.depth_quasi_static_m : std::nan(""));
    s.set(p + "horizontal_force_quasi_static_N_per_m", r.horizontal_force_quasi_static_N_per_m);
    s.set(p + "horizontal_force_dem_N_per_m", r.horizontal_force_dem_N_per_m);
    s.set(p + "horizontal_force_dem_stderr_N_per_m", r.horizontal_force_dem_stderr_N_per_m);
    const auto rel = [](double a, double b) { return b > 0 ? (a - b) / b : std::nan(""); };
    s.set(p + "horizontal_force_dem_minus_quasi_static_fraction",
          rel(r.horizontal_force_dem_N_per_m, r.horizontal_force_quasi_static_N_per_m));
    s.set(p + "control", std::string(r.scratch ? "depth" : "force"));
    if (r.scratch) {  // held to the table's depth: the DEM's thrust against the force the string applied
      s.set(p + "thrust_dem_N_per_m", r.thrust_dem_N_per_m);
      s.set(p + "thrust_dem_stderr_N_per_m", r.thrust_dem_stderr_N_per_m);
      s.set(p + "thrust_dem_minus_applied_fraction", rel(r.thrust_dem_N_per_m, r.mean_force_N_per_m));
    }
    s.set(p + "wall_seconds", r.wall_seconds);
  }
}

}  // namespace drillsim::app
