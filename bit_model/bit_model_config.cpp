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
  return s;
}

namespace {
SurrogateTable load_table(const Config& c, const std::string& key, const std::map<std::string, double>& pins,
                          InterpolationOptions pin_options) {
  const auto file = c.path(key);
  SurrogateTable t;
  try {
    t = SurrogateTable::read(file);
  } catch (const InputError& e) {
    c.fail(key, e.what());
  }
  std::map<std::string, double> mine;
  for (const auto& [name, v] : pins) {
    if (t.has_axis(name)) mine[name] = v;
  }
  for (const auto& a : t.axes()) {
    if (a.name != table_axis::force && a.name != table_axis::speed && a.name != table_axis::bhp && !mine.count(a.name)) {
      if (a.size() == 1) {
        mine[a.name] = a.values[0];
      } else {
        c.fail(key, fmt::format("the table has an axis '{}' ({} points); pin it under 'table_axes'", a.name, a.size()));
      }
    }
  }
  if (!mine.empty()) {
    try {
      t = pin_axes(t, mine, pin_options);
    } catch (const std::exception& e) {
      c.fail(key, e.what());
    }
  }
  return t;
}
}  // namespace

std::vector<TableSpec> read_table_specs(const Config& root, InterpolationOptions pin_options) {
  std::map<std::string, double> pins;
  // Pinned axes are read as plain SI numbers keyed by the axis name (its unit is in the name).
  const Config ta = root.child_or_empty("table_axes");
  for (const char* name : {"amplitude_N_per_m", "frequency_Hz"}) {
    if (ta.has(name)) pins[name] = ta.number(name);
  }
  std::vector<TableSpec> specs;
  if (root.has("tables")) {
    if (root.has("table")) root.fail("tables", "give either 'table' or 'tables', not both");
    for (const Config& t : root.map_list("tables")) {
      TableSpec s{load_table(t, "file", pins, pin_options), std::nullopt};
      if (t.has("back_rake")) s.back_rake = t.quantity("back_rake", Quantity::Angle);
      specs.push_back(std::move(s));
    }
  } else {
    specs.push_back({load_table(root, "table", pins, pin_options), std::nullopt});
    if (root.has("table_back_rake")) specs.back().back_rake = root.quantity("table_back_rake", Quantity::Angle);
  }
  return specs;
}

}  // namespace drillsim::bit
