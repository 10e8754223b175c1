#include "bit_model/bit_model_config.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim::bit {

std::optional<std::size_t> ring_preset(const std::string& name) {
  if (name == "coarse") return 50;
  if (name == "default") return 150;
  if (name == "fine") return 600;
  return std::nullopt;
}

IntervalOptions read_interval_options(const Config& m) {
  IntervalOptions iv;
  if (m.kind("interval") == "scalar") {
    const std::string v = m.string("interval", "default", {"none", "default"});
    iv.enabled = v != "none";
    return iv;
  }
  const Config c = m.child_or_empty("interval");
  iv.spread_k = c.number("spread_k", 1.0, Bounds::closed(0.0, 10.0));
  iv.interpolation = c.boolean("interpolation", true);
  return iv;
}

ModelSettings read_model_settings(const Config& m) {
  ModelSettings s;
  BitModelOptions& o = s.options;
  if (m.kind("rings") == "scalar") {
    const std::string text = m.string("rings", "default");
    if (const auto k = ring_preset(text)) {
      o.rings = *k;
      s.rings_preset = text;
    } else {
      try {
        const long k = std::stol(text);
        if (k < 1 || k > 1000000) m.fail("rings", "must be between 1 and 1000000");
        o.rings = static_cast<std::size_t>(k);
        s.rings_preset = "custom";
      } catch (const std::logic_error&) {
        m.fail("rings", fmt::format("'{}' is neither a preset (coarse, default, fine) nor a number", text));
      }
    }
  } else {
    m.string("rings", "default");
    o.rings = 150;
    s.rings_preset = "default";
  }
  const std::string scheme = m.string("interpolation", "multilinear", {"multilinear", "monotone_cubic"});
  o.scheme = scheme == "multilinear" ? InterpolationScheme::multilinear : InterpolationScheme::monotone_cubic;
  o.range.clamp = m.boolean("clamp", false);
  o.range.low_speed_clamp = m.string("low_speed", "clamp", {"clamp", "error"}) == "clamp";
  o.load_share = m.string("load_share", "equal", {"equal", "swept_width"}) == "equal" ? LoadShare::equal : LoadShare::swept_width;
  o.overload_force_per_width = m.quantity("overload_force_per_width", Quantity::ForcePerLength, 0.0, Bounds::non_negative());
  o.back_rake_tolerance = m.quantity("back_rake_tolerance", Quantity::Angle, o.back_rake_tolerance, Bounds::positive());
  s.settle = m.boolean("settle", true);
  s.interval = read_interval_options(m);
  return s;
}

namespace {
SurrogateTable load_table(const TableRef& ref, InterpolationOptions pin_options) {
  const auto fail = [&ref](const std::string& msg) { throw InputError(ref.where + ": " + msg); };
  SurrogateTable t;
  try {
    t = SurrogateTable::read(ref.file);
  } catch (const InputError& e) {
    fail(e.what());
  }
  std::map<std::string, double> mine;
  for (const auto& [name, v] : ref.pins) {
    if (t.has_axis(name)) mine[name] = v;
  }
  for (const auto& a : t.axes()) {
    if (a.name != table_axis::force && a.name != table_axis::speed && a.name != table_axis::bhp && !mine.count(a.name)) {
      if (a.size() == 1) {
        mine[a.name] = a.values[0];
      } else {
        fail(fmt::format("the table has an axis '{}' ({} points); pin it under 'table_axes'", a.name, a.size()));
      }
    }
  }
  if (!mine.empty()) {
    try {
      t = pin_axes(t, mine, pin_options);
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }
  return t;
}
}  // namespace

std::vector<TableRef> read_table_refs(const Config& root, bool must_exist, std::optional<std::string> default_table) {
  std::map<std::string, double> pins;
  // Pinned axes are read as plain SI numbers keyed by the axis name (its unit is in the name).
  const Config ta = root.child_or_empty("table_axes");
  for (const char* name : {"amplitude_N_per_m", "frequency_Hz"}) {
    if (ta.has(name)) pins[name] = ta.number(name);
  }
  std::vector<TableRef> refs;
  if (root.has("tables")) {
    if (root.has("table")) root.fail("tables", "give either 'table' or 'tables', not both");
    for (const Config& t : root.map_list("tables")) {
      TableRef r{t.path("file", must_exist), std::nullopt, pins, t.where("file")};
      if (t.has("back_rake")) r.back_rake = t.quantity("back_rake", Quantity::Angle);
      refs.push_back(std::move(r));
    }
  } else {
    refs.push_back({root.path("table", must_exist, default_table), std::nullopt, pins, root.where("table")});
    if (root.has("table_back_rake")) refs.back().back_rake = root.quantity("table_back_rake", Quantity::Angle);
  }
  return refs;
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ea, eb;
  return std::filesystem::weakly_canonical(a, ea) == std::filesystem::weakly_canonical(b, eb);
}

std::vector<ComparedTable> read_compared_tables(const Config& root, const std::vector<TableRef>& own) {
  std::vector<ComparedTable> out;
  if (!root.has("compare_tables")) return out;
  if (own.size() != 1)
    root.fail("compare_tables", "compares the scene's one table with others, and this scene reads several ('tables')");
  for (const Config& t : root.map_list("compare_tables")) {
    ComparedTable c;
    c.label = t.string("label");
    if (c.label.empty()) t.fail("label", "is empty: say which modelling choice the table was made under");
    for (const ComparedTable& o : out)
      if (o.label == c.label) t.fail("label", fmt::format("'{}' names two compared tables", c.label));
    c.ref = own.front();
    c.ref.file = t.path("table", true);
    c.ref.where = t.where("table");
    if (same_file(c.ref.file, own.front().file))
      t.fail("table", "is the scene's own table (a scene whose table is set to a compared one needs "
                      "'compare_tables' set too, e.g. to [])");
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<TableSpec> load_table_specs(const std::vector<TableRef>& refs, InterpolationOptions pin_options) {
  std::vector<TableSpec> specs;
  for (const TableRef& r : refs) specs.push_back({load_table(r, pin_options), r.back_rake});
  return specs;
}

std::vector<TableSpec> read_table_specs(const Config& root, InterpolationOptions pin_options,
                                        std::optional<std::string> default_table) {
  return load_table_specs(read_table_refs(root, true, std::move(default_table)), pin_options);
}

RockStrength read_rock_strength(const Config& rock) {
  RockStrength r;
  if (rock.has("ucs")) r.ucs = rock.quantity("ucs", Quantity::Pressure, std::nullopt, Bounds::positive());
  Bounds phi;
  phi.min = 0.0;
  phi.max = 1.5;  // rad, below 86°: (1 + sin φ)/(1 − sin φ) stays finite
  r.friction_angle = rock.quantity("friction_angle", Quantity::Angle, r.friction_angle, phi);
  return r;
}

}  // namespace drillsim::bit
