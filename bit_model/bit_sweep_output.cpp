// results.h5 and CSV tables of a bit sweep (see bit_sweep.hpp and docs/bit_model.md, "Outputs").
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "bit_model/bit_sweep.hpp"
#include "core/atomic_file.hpp"
#include "core/hdf5_io.hpp"
#include "core/series_writer.hpp"

namespace drillsim::bit {

namespace {
constexpr double m_per_s_to_m_per_h = 3600.0;
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

struct Column {
  std::string name;
  std::vector<double> values;
};

// The columns as the series writer's (pointing into cols); with field units, each column in an SI
// unit of the table gets its field column right after it (the factor applied in the CSV).
std::vector<SeriesColumn> series_of(const std::vector<Column>& cols, UnitSystem units) {
  std::vector<SeriesColumn> out;
  for (const Column& c : cols) {
    out.push_back({c.name, &c.values});
    if (units == UnitSystem::Si) continue;
    if (const auto f = field_column_of(c.name)) out.push_back({f->name, &c.values, f->factor});
  }
  return out;
}

void write_csv(const std::filesystem::path& file, const std::vector<Column>& si_cols, UnitSystem units) {
  write_text_atomically(file, series_csv(series_of(si_cols, units), {10, true}));
}

void write_columns(h5::Writer& w, const std::string& group, const std::vector<Column>& cols) {
  write_series(w, group, series_of(cols, UnitSystem::Si));
}

std::vector<Column> sweep_columns(const LayoutRun& run) {
  std::vector<Column> c = {{"wob_N", {}}, {"rpm", {}}, {"bhp_Pa", {}}, {"rop_m_per_h", {}}, {"tob_N_m", {}},
                           {"mse_rotary_Pa", {}}, {"mse_teale_Pa", {}}, {"ring_rop_cv", {}},
                           {"ring_rop_max_over_min", {}}, {"imbalance_fraction", {}}, {"force_centre_offset_m", {}},
                           {"max_depth_over_exposure", {}}, {"settled_rop_m_per_h", {}}, {"settled_tob_N_m", {}},
                           {"settled_mse_rotary_Pa", {}}, {"settled_mse_teale_Pa", {}}, {"settled_ring_rop_cv", {}},
                           {"settled_imbalance_fraction", {}}, {"overloaded_cutters", {}}, {"settled_iterations", {}},
                           {"clamped_queries", {}}, {"low_speed_queries", {}}};
  for (const auto& p : run.points) {
    const bool s = p.has_settled;
    const double v[] = {p.op.wob, p.op.rpm, p.op.bhp, p.loaded.rop * m_per_s_to_m_per_h, p.loaded.tob, p.loaded.mse_rotary,
                        p.loaded.mse_teale, p.loaded_stability.ring_rop_cv, p.loaded_stability.ring_rop_max_over_min,
                        p.loaded_stability.imbalance_fraction, p.loaded_stability.force_centre_offset,
                        p.loaded_stability.max_depth_over_exposure,
                        s ? p.settled.rop * m_per_s_to_m_per_h : nan_value, s ? p.settled.tob : nan_value,
                        s ? p.settled.mse_rotary : nan_value, s ? p.settled.mse_teale : nan_value,
                        s ? p.settled_stability.ring_rop_cv : nan_value, s ? p.settled_stability.imbalance_fraction : nan_value,
                        s ? static_cast<double>(p.overloaded_cutters.size()) : nan_value,
                        s ? static_cast<double>(p.settle.iterations) : nan_value, static_cast<double>(p.counts.clamped()),
                        static_cast<double>(p.counts.low_speed_queries)};
    for (std::size_t i = 0; i < c.size(); ++i) c[i].values.push_back(v[i]);
  }
  return c;
}

std::vector<Column> ring_columns(const BitModel& m, const PointReport& p) {
  const RingGeometry& g = m.rings();
  std::vector<Column> c = {{"mid_radius_m", g.mid_radius}, {"area_m2", g.area}, {"passes", {}}, {"coverage", g.coverage},
                           {"rop_m_per_h", {}}, {"depth_per_rev_m", p.loaded.ring_depth_per_rev},
                           {"settled_rop_m_per_h", {}}, {"settled_depth_per_rev_m", {}}};
  for (std::size_t k = 0; k < g.ring_count; ++k) {
    c[2].values.push_back(g.passes[k]);
    c[4].values.push_back(p.loaded.ring_rop[k] * m_per_s_to_m_per_h);
    c[6].values.push_back(p.has_settled ? p.settled.ring_rop[k] * m_per_s_to_m_per_h : nan_value);
    c[7].values.push_back(p.has_settled ? p.settled.ring_depth_per_rev[k] : nan_value);
  }
  return c;
}

std::vector<Column> cutter_columns(const BitModel& m, const PointReport& p) {
  std::vector<Column> c = {{"radius_m", {}}, {"angle_rad", {}}, {"diameter_m", {}}, {"swept_width_m", {}}, {"blade", {}},
                           {"back_rake_rad", {}}, {"side_rake_rad", {}}, {"exposure_m", {}}, {"table", {}},
                           {"force_N", {}}, {"tangential_N", {}}, {"mean_depth_m", {}}, {"max_depth_m", {}},
                           {"settled_force_N", {}}, {"settled_tangential_N", {}}, {"settled_max_depth_m", {}},
                           {"overloaded", {}}};
  const auto& cutters = m.layout().cutters;
  for (std::size_t i = 0; i < cutters.size(); ++i) {
    const CutterDef& k = cutters[i];
    bool over = false;
    for (auto o : p.overloaded_cutters) over = over || o == i;
    const bool s = p.has_settled;
    const double v[] = {k.radius, k.angle, k.diameter, k.swept_width(), static_cast<double>(k.blade), k.back_rake,
                        k.side_rake, k.exposure ? *k.exposure : nan_value, static_cast<double>(m.table_of_cutter(i)),
                        p.loaded.cutter_force[i], p.loaded.cutter_tangential[i], p.loaded.cutter_mean_depth[i],
                        p.loaded.cutter_max_depth[i], s ? p.settled.cutter_force[i] : nan_value,
                        s ? p.settled.cutter_tangential[i] : nan_value, s ? p.settled.cutter_max_depth[i] : nan_value,
                        over ? 1.0 : 0.0};
    for (std::size_t j = 0; j < c.size(); ++j) c[j].values.push_back(v[j]);
  }
  return c;
}
}  // namespace

void write_sweep_outputs(const std::filesystem::path& dir, const std::vector<const BitModel*>& models,
                         const std::vector<LayoutRun>& runs, const std::string& table_note, UnitSystem units) {
  std::filesystem::create_directories(dir);
  h5::Writer w(dir / "results.h5");
  std::vector<std::string> names;
  std::vector<Column> ranking = {{"rop_m_per_h", {}}, {"mse_rotary_Pa", {}}, {"ring_rop_cv", {}},
                                 {"imbalance_fraction", {}}, {"settled_rop_m_per_h", {}}, {"cutter_count", {}},
                                 {"bit_radius_m", {}}, {"uncovered_rings", {}}};
  for (std::size_t l = 0; l < models.size(); ++l) {
    const BitModel& m = *models[l];
    const LayoutRun& run = runs[l];
    const std::string name = safe_name(m.layout().name);
    names.push_back(m.layout().name);
    const std::string g = "/layouts/" + name;
    const auto sweep = sweep_columns(run);
    write_columns(w, g + "/sweep", sweep);
    const PointReport& nominal = run.points.front();
    const auto rings = ring_columns(m, nominal);
    const auto cutters = cutter_columns(m, nominal);
    write_columns(w, g + "/rings", rings);
    write_columns(w, g + "/cutters", cutters);
    std::vector<std::string> cutter_names;
    for (const auto& c : m.layout().cutters) cutter_names.push_back(c.name);
    w.write_strings(g + "/cutters/name", cutter_names);
    w.attribute(g, "name", m.layout().name);
    w.attribute(g, "bit_radius_m", m.layout().bit_radius);
    w.attribute(g, "cutter_count", static_cast<std::int64_t>(m.cutter_count()));
    w.attribute(g, "rings", static_cast<std::int64_t>(m.rings().ring_count));
    w.attribute(g, "nominal_wob_N", nominal.op.wob);
    w.attribute(g, "nominal_rpm", nominal.op.rpm);
    w.attribute(g, "nominal_bhp_Pa", nominal.op.bhp);
    write_csv(dir / ("sweep_" + name + ".csv"), sweep, units);
    write_csv(dir / ("rings_" + name + ".csv"), rings, units);
    write_csv(dir / ("cutters_" + name + ".csv"), cutters, units);
    const double v[] = {nominal.loaded.rop * m_per_s_to_m_per_h, nominal.loaded.mse_rotary,
                        nominal.loaded_stability.ring_rop_cv, nominal.loaded_stability.imbalance_fraction,
                        nominal.has_settled ? nominal.settled.rop * m_per_s_to_m_per_h : nan_value,
                        static_cast<double>(m.cutter_count()), m.layout().bit_radius,
                        static_cast<double>(nominal.loaded_stability.uncovered_rings)};
    for (std::size_t j = 0; j < ranking.size(); ++j) ranking[j].values.push_back(v[j]);
  }
  w.write_strings("/layout_names", names);
  write_columns(w, "/comparison", ranking);
  w.attribute("/", "kind", std::string("bit_run"));
  w.attribute("/", "table", table_note);
  w.stamp_provenance();
  w.commit();
  // layouts.csv: the comparison at the nominal point, one row per layout.
  const std::vector<SeriesColumn> ranking_cols = series_of(ranking, units);
  std::string text = "layout";
  for (const auto& c : ranking_cols) text += "," + c.name;
  text += "\n";
  for (std::size_t l = 0; l < names.size(); ++l) {
    text += names[l];
    for (const auto& c : ranking_cols) {
      const double v = c.factor * (*c.values)[l];
      text += ',';
      if (std::isfinite(v)) text += fmt::format("{:.10g}", v);
    }
    text += "\n";
  }
  write_text_atomically(dir / "layouts.csv", text);
}

}  // namespace drillsim::bit
