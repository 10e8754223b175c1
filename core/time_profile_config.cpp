#include "core/time_profile_config.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/hdf5_io.hpp"

namespace drillsim {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',' || c == ';' || c == ' ' || c == '\t' || c == '\r') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool to_double(const std::string& s, double* v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*v);
}

TimeProfile read_cutter_profile(const Config& c, Quantity q) {
  const fs::path file = c.path("profile");
  const long cutter = c.integer("cutter", std::nullopt, Bounds::at_least(1));
  const h5::Reader r(file);
  std::vector<std::size_t> shape;
  const auto force = r.read("/cutters/force_N", &shape);
  const auto time = r.read("/cutters/time_s");
  if (shape.size() != 2 || shape[1] != time.size()) {
    c.fail("profile", fmt::format("{}: /cutters/force_N must be [cutters, {}] to match /cutters/time_s", file.string(), time.size()));
  }
  if (static_cast<std::size_t>(cutter) > shape[0]) {
    c.fail("cutter", fmt::format("{} holds {} cutters; there is no cutter {}", file.string(), shape[0], cutter));
  }
  const std::size_t row = static_cast<std::size_t>(cutter - 1);
  double divisor = 1.0;
  if (q == Quantity::ForcePerLength) {
    if (!r.exists("/cutters/width_m")) c.fail("profile", fmt::format("{}: no /cutters/width_m to turn N into N/m", file.string()));
    divisor = r.read("/cutters/width_m").at(row);
    if (!(divisor > 0)) c.fail("cutter", fmt::format("cutter {} has a width of {:g} m", cutter, divisor));
  } else if (q != Quantity::Force) {
    c.fail("profile", "a per-cutter profile holds forces; this key is not a force");
  }
  std::vector<double> v(time.size());
  for (std::size_t j = 0; j < time.size(); ++j) v[j] = force[row * time.size() + j] / divisor;
  try {
    return TimeProfile::tabulated(time, v, fmt::format("{} cutter {}", file.string(), cutter));
  } catch (const std::invalid_argument& e) {
    c.fail("profile", fmt::format("{}: {}", file.string(), e.what()));
  }
}

}  // namespace

TimeProfile read_profile_csv(const fs::path& file, int time_column, int value_column, double value_factor) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot open the file", file.string()));
  std::vector<double> t, v;
  std::string line;
  int lineno = 0;
  bool seen_data = false;
  const int need = std::max(time_column, value_column) + 1;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    const auto f = split_fields(line);
    if (f.empty()) continue;
    double a = 0, b = 0;
    const bool numeric = static_cast<int>(f.size()) >= need && to_double(f[static_cast<std::size_t>(time_column)], &a) &&
                         to_double(f[static_cast<std::size_t>(value_column)], &b);
    if (!numeric) {
      if (!seen_data && t.empty()) {  // a header line
        seen_data = true;
        continue;
      }
      throw InputError(fmt::format("{}:{}: expected at least {} numbers (time in s in column {}, value in column {})",
                                   file.string(), lineno, need, time_column + 1, value_column + 1));
    }
    seen_data = true;
    if (!t.empty() && !(a > t.back())) {
      throw InputError(fmt::format("{}:{}: time {:g} s does not increase (previous {:g} s)", file.string(), lineno, a, t.back()));
    }
    t.push_back(a);
    v.push_back(b * value_factor);
  }
  if (t.empty()) throw InputError(fmt::format("{}: no data rows", file.string()));
  return TimeProfile::tabulated(std::move(t), std::move(v), file.string());
}

TimeProfile read_time_profile(const Config& parent, const std::string& key, Quantity q, std::optional<double> fallback,
                              Bounds bounds) {
  TimeProfile p;
  const std::string kind = parent.kind(key);
  if (kind.empty() || kind == "scalar") {
    p = TimeProfile::constant(parent.quantity(key, q, fallback, bounds));
    return p;
  }
  if (kind == "list") parent.fail(key, "expected a value or a map (mean/amplitude/frequency, terms, csv or profile)");
  const Config c = parent.child(key);
  if (c.has("csv")) {
    const fs::path file = c.path("csv");
    const std::string unit = c.string("unit", std::string());
    double factor = 1.0;
    if (!unit.empty()) {
      std::string why;
      const auto f = parse_quantity("1 " + unit, q, 1.0, &why);
      if (!f) c.fail("unit", why);
      factor = *f;
    }
    const long tc = c.integer("time_column", 0, Bounds::at_least(0));
    const long vc = c.integer("value_column", 1, Bounds::at_least(0));
    try {
      p = read_profile_csv(file, static_cast<int>(tc), static_cast<int>(vc), factor);
    } catch (const InputError& e) {
      c.fail("csv", e.what());
    }
  } else if (c.has("profile")) {
    p = read_cutter_profile(c, q);
  } else {
    const double mean = c.quantity("mean", q, std::nullopt);
    std::vector<SineTerm> terms;
    if (c.has("terms")) {
      for (const Config& t : c.map_list("terms")) {
        SineTerm s;
        s.amplitude = t.number("amplitude", std::nullopt);
        s.frequency = t.quantity("frequency", Quantity::Frequency, std::nullopt, Bounds::positive());
        s.phase = t.quantity("phase", Quantity::Angle, 0.0);
        terms.push_back(s);
      }
    } else if (c.has("amplitude") || c.has("frequency")) {
      SineTerm s;
      s.amplitude = c.number("amplitude", std::nullopt);
      s.frequency = c.quantity("frequency", Quantity::Frequency, std::nullopt, Bounds::positive());
      s.phase = c.quantity("phase", Quantity::Angle, 0.0);
      terms.push_back(s);
    }
    p = TimeProfile::sines(mean, std::move(terms));
  }
  const double lo = p.lower_bound(), hi = p.upper_bound();
  if (const auto bad = bounds.violation(lo); !bad.empty()) {
    parent.fail(key, fmt::format("the profile {} reaches {:g} (SI), which {}", p.describe(), lo, bad));
  }
  if (const auto bad = bounds.violation(hi); !bad.empty()) {
    parent.fail(key, fmt::format("the profile {} reaches {:g} (SI), which {}", p.describe(), hi, bad));
  }
  return p;
}

}  // namespace drillsim
