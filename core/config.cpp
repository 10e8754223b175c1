#include "core/config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim {
namespace fs = std::filesystem;

struct Config::Shared {
  struct Opened {
    std::string path;
    YAML::Node node;
    fs::path file;
  };
  std::vector<Opened> opened;
  std::map<std::string, std::set<std::string>> used;   // map path -> keys read
  std::map<std::string, std::set<std::string>> asked;  // map path -> keys looked up (present or not)
  std::map<std::string, std::string> overrides;        // full key path -> YAML text
  std::set<std::string> applied;                       // overrides placed into a map
  std::vector<std::string> problems;                   // recorded by problem(), thrown together later
  YAML::Node resolved{YAML::NodeType::Map};
};

namespace {

std::string join_path(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

std::string line_of(const fs::path& file, const YAML::Node& n) {
  const auto m = n.Mark();
  if (m.line < 0) return file.string();
  return fmt::format("{}:{}", file.string(), m.line + 1);
}

// Split "a.b[2].c" into segments {"a", "b[2]", "c"}.
std::vector<std::string> split_path(const std::string& p) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : p) {
    if (c == '.') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

}  // namespace

// Damerau-Levenshtein distance (optimal string alignment): insertions, deletions, substitutions and
// transpositions of two neighbouring letters each count 1, so the typo 'rmp' is 1 from 'rpm' and 2
// from 'bhp'. Exposed (config.hpp) for its test.
std::size_t key_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string closest_key(const std::string& typed, const std::set<std::string>& known) {
  // The nearest known key within 2 edits (1 for keys of up to 3 letters, where 2 edits reach almost
  // anything); ties go to the one that keeps the typed key's first letter, then alphabetical order.
  const std::size_t limit = typed.size() <= 3 ? 1 : 2;
  std::string best;
  std::size_t best_d = limit + 1;
  bool best_first = false;
  for (const auto& k : known) {
    if (k == typed) continue;
    const std::size_t d = key_distance(typed, k);
    const bool first = !k.empty() && !typed.empty() && k[0] == typed[0];
    if (d < best_d || (d == best_d && first && !best_first)) {
      best_d = d;
      best = k;
      best_first = first;
    }
  }
  return best;
}

namespace {

// A key given twice in one map: yaml-cpp keeps both and reads the first, so the second would be
// silently ignored. Every map of the document is checked, lists of maps included.
void find_duplicate_keys(const YAML::Node& n, const std::string& file, const std::string& path,
                         std::vector<std::string>& out) {
  if (n.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) continue;
      const std::string k = kv.first.Scalar();
      const std::string full = path.empty() ? k : path + "." + k;
      const int line = kv.first.Mark().line + 1;
      if (const auto it = first_line.find(k); it != first_line.end()) {
        out.push_back(fmt::format("{}:{}: key '{}': given twice (first at line {}); give it once", file, line, full,
                                  it->second));
      } else {
        first_line[k] = line;
      }
      find_duplicate_keys(kv.second, file, full, out);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) find_duplicate_keys(n[i], file, fmt::format("{}[{}]", path, i), out);
  }
}

YAML::Node parse_yaml_file(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot open the file", file.string()));
  try {
    return YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: YAML syntax error: {}", file.string(), e.mark.line + 1, e.msg));
  }
}

// Lines of a document's duplicated keys; `path` is the dotted key of the document's root map.
std::vector<std::string> duplicate_keys(const YAML::Node& root, const std::string& file, const std::string& path) {
  std::vector<std::string> out;
  find_duplicate_keys(root, file, path, out);
  return out;
}

std::vector<std::pair<std::string, std::string>> parse_overrides(const std::vector<std::string>& overrides) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(fmt::format("--set '{}': expected key.path=value", o));
    }
    out.emplace_back(o.substr(0, eq), o.substr(eq + 1));
  }
  return out;
}

}  // namespace

std::string Bounds::violation(double v) const {
  if (!std::isfinite(v)) return "must be a finite number";
  const bool lo_bad = min && (min_exclusive ? !(v > *min) : !(v >= *min));
  const bool hi_bad = max && (max_exclusive ? !(v < *max) : !(v <= *max));
  if (!lo_bad && !hi_bad) return {};
  if (min && max) {
    return fmt::format("must be in {}{:g}, {:g}{}", min_exclusive ? "(" : "[", *min, *max, max_exclusive ? ")" : "]");
  }
  if (min) return fmt::format("must be {} {:g}", min_exclusive ? ">" : ">=", *min);
  return fmt::format("must be {} {:g}", max_exclusive ? "<" : "<=", *max);
}

Config::Config(std::shared_ptr<Shared> shared, YAML::Node node, fs::path file, std::string path)
    : shared_(std::move(shared)), node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

Config Config::load(const fs::path& file, const std::vector<std::string>& overrides) {
  if (!fs::exists(file)) throw InputError(fmt::format("{}: no such file", file.string()));
  auto shared = std::make_shared<Shared>();
  for (auto& [k, v] : parse_overrides(overrides)) shared->overrides[k] = v;
  YAML::Node root = parse_yaml_file(file);
  if (!root.IsMap()) throw InputError(fmt::format("{}: the file must hold a YAML map of keys", file.string()));
  shared->problems = duplicate_keys(root, file.string(), "");
  Config dummy(shared, YAML::Node(YAML::NodeType::Map), file, "");
  return dummy.open("", root, file);
}

Config Config::parse(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  auto shared = std::make_shared<Shared>();
  for (auto& [k, v] : parse_overrides(overrides)) shared->overrides[k] = v;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: YAML syntax error: {}", name, e.mark.line + 1, e.msg));
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(fmt::format("{}: the text must hold a YAML map of keys", name));
  shared->problems = duplicate_keys(root, name, "");
  Config dummy(shared, YAML::Node(YAML::NodeType::Map), name, "");
  return dummy.open("", root, name);
}

Config Config::open(const std::string& key, YAML::Node node, fs::path file) const {
  const std::string p = key.empty() && path_.empty() ? std::string() : join_path(path_, key);
  // Apply command-line overrides that name a key directly inside this map.
  for (const auto& [k, v] : shared_->overrides) {
    const std::string prefix = p.empty() ? std::string() : p + ".";
    if (k.size() <= prefix.size() || k.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.substr(prefix.size());
    if (rest.find('.') != std::string::npos) continue;
    YAML::Node value;
    try {
      value = YAML::Load(v);
    } catch (const YAML::Exception& e) {
      throw InputError(fmt::format("command line --set {}: cannot read '{}': {}", k, v, e.msg));
    }
    // `--set key=null` (or `~`, or nothing after '=') removes the key, so the scene reads it as not set (its
    // default, or none) — as a file without the key would; keeping a null there would leave a key nothing reads.
    if (value.IsNull()) node.remove(rest);
    else node[rest] = value;
    shared_->applied.insert(k);
  }
  shared_->opened.push_back({p, node, file});
  return Config(shared_, node, std::move(file), p);
}

std::string Config::full(const std::string& key) const { return join_path(path_, key); }

bool Config::has(const std::string& key) const {
  const YAML::Node& c = node_;
  return c.IsMap() && c[key].IsDefined() && !c[key].IsNull();
}

void Config::touch(const std::string& key) const {
  shared_->used[path_].insert(key);
  shared_->asked[path_].insert(key);
}

YAML::Node Config::lookup(const std::string& key) const {
  shared_->asked[path_].insert(key);
  const YAML::Node& c = node_;
  if (!c.IsMap()) return YAML::Node();
  YAML::Node n = c[key];
  if (n.IsDefined()) shared_->used[path_].insert(key);
  return n;
}

std::string Config::where(const std::string& key) const {
  if (key.empty()) {  // the map itself
    if (path_.empty()) return file_.string();
    return fmt::format("{}: key '{}'", line_of(file_, node_), path_);
  }
  const std::string k = full(key);
  if (shared_->applied.count(k)) return fmt::format("command line --set {}", k);
  const YAML::Node& c = node_;
  if (c.IsMap() && c[key].IsDefined()) return fmt::format("{}: key '{}'", line_of(file_, c[key]), k);
  return fmt::format("{}: key '{}'", line_of(file_, node_), k);
}

std::string Config::misspelt_hint(const std::string& key) const {
  // A required key is missing: a key of this map that nothing has read and that is within a typo of
  // it is most likely the same key misspelt ('loadingg:' for 'loading:'); name it.
  if (key.empty() || !node_.IsMap()) return {};
  const auto& used = shared_->used[path_];
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) continue;
    const std::string k = kv.first.Scalar();
    if (k == key || used.count(k)) continue;
    if (closest_key(k, {key}) == key)
      return fmt::format(" ({}: key '{}' is not a known key: did you mean '{}'?)", line_of(file_, kv.first),
                         join_path(path_, k), key);
  }
  return {};
}

void Config::fail(const std::string& key, const std::string& message) const {
  std::string text = fmt::format("{}: {}", where(key), message);
  if (message.rfind("missing", 0) == 0) text += misspelt_hint(key);
  // The recorded problems go into this message (and out of the list: one report holds each once).
  if (!shared_->problems.empty()) text = fmt::format("{}\n{}", fmt::join(shared_->problems, "\n"), text);
  shared_->problems.clear();
  throw InputError(text);
}

void Config::problem(const std::string& key, const std::string& message) const {
  std::string text = fmt::format("{}: {}", where(key), message);
  auto& list = shared_->problems;
  if (std::find(list.begin(), list.end(), text) == list.end()) list.push_back(std::move(text));  // a key read twice
}

void Config::throw_problems() const {
  if (shared_->problems.empty()) return;
  const std::string text = fmt::format("{}", fmt::join(shared_->problems, "\n"));
  shared_->problems.clear();
  throw InputError(text);
}

void Config::throw_with_problems(const std::exception& e) const {
  if (shared_->problems.empty()) throw InputError(e.what());
  const std::string text = fmt::format("{}\n{}", fmt::join(shared_->problems, "\n"), e.what());
  shared_->problems.clear();
  throw InputError(text);
}

void Config::record(const std::string& key, const YAML::Node& value) const {
  YAML::Node cur = shared_->resolved;
  const auto segs = split_path(full(key));
  for (std::size_t s = 0; s < segs.size(); ++s) {
    std::string name = segs[s];
    long index = -1;
    if (const auto br = name.find('['); br != std::string::npos) {
      index = std::stol(name.substr(br + 1));
      name = name.substr(0, br);
    }
    const bool last = s + 1 == segs.size();
    if (index < 0) {
      if (last) {
        cur[name] = YAML::Clone(value);
      } else {
        if (!cur[name].IsMap()) cur[name] = YAML::Node(YAML::NodeType::Map);
        cur.reset(cur[name]);
      }
    } else {
      if (!cur[name].IsSequence()) cur[name] = YAML::Node(YAML::NodeType::Sequence);
      YAML::Node seq = cur[name];
      while (static_cast<long>(seq.size()) <= index) seq.push_back(YAML::Node(YAML::NodeType::Map));
      if (last) {
        seq[index] = YAML::Clone(value);
      } else {
        cur.reset(seq[index]);
      }
    }
  }
}

std::string Config::scalar_text(const std::string& key, const YAML::Node& n) const {
  if (!n.IsScalar()) fail(key, "expected a single value, not a " + std::string(n.IsMap() ? "map" : "list"));
  return n.Scalar();
}

double Config::quantity(const std::string& key, Quantity q, std::optional<double> fallback, Bounds bounds,
                        double bare_factor) const {
  const YAML::Node n = lookup(key);
  double v = 0.0;
  if (!n.IsDefined() || n.IsNull()) {
    if (!fallback) fail(key, fmt::format("missing; expected {} (e.g. in {})", quantity_name(q), units_for(q)));
    v = *fallback;
    record(key, YAML::Node(v));
  } else {
    std::string why;
    const auto parsed = parse_quantity(scalar_text(key, n), q, bare_factor, &why);
    // With a default to stand in for it, a bad value is recorded and reading goes on (all problems
    // of a scene are reported together); without one, nothing sensible can follow.
    if (!parsed && fallback) {
      problem(key, why);
      return *fallback;
    }
    if (!parsed) fail(key, why);
    v = *parsed;
    record(key, n);
  }
  if (const auto bad = bounds.violation(v); !bad.empty()) {
    if (fallback && n.IsDefined() && !n.IsNull()) {
      problem(key, fmt::format("{:g} (SI) {}", v, bad));
      return *fallback;
    }
    fail(key, fmt::format("{:g} (SI) {}", v, bad));
  }
  return v;
}

double Config::number(const std::string& key, std::optional<double> fallback, Bounds bounds) const {
  return quantity(key, Quantity::Dimensionless, fallback, bounds);
}

long Config::integer(const std::string& key, std::optional<long> fallback, Bounds bounds) const {
  const YAML::Node n = lookup(key);
  long v = 0;
  if (!n.IsDefined() || n.IsNull()) {
    if (!fallback) fail(key, "missing; expected a whole number");
    v = *fallback;
    record(key, YAML::Node(v));
  } else {
    const std::string t = scalar_text(key, n);
    try {
      std::size_t used = 0;
      v = std::stol(t, &used);
      if (used != t.size()) throw std::invalid_argument(t);
    } catch (const std::exception&) {
      if (fallback) {
        problem(key, fmt::format("'{}' is not a whole number", t));
        return *fallback;
      }
      fail(key, fmt::format("'{}' is not a whole number", t));
    }
    record(key, n);
  }
  if (const auto bad = bounds.violation(static_cast<double>(v)); !bad.empty()) {
    if (fallback && n.IsDefined() && !n.IsNull()) {
      problem(key, fmt::format("{} {}", v, bad));
      return *fallback;
    }
    fail(key, fmt::format("{} {}", v, bad));
  }
  return v;
}

bool Config::boolean(const std::string& key, std::optional<bool> fallback) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) {
    if (!fallback) fail(key, "missing; expected true or false");
    record(key, YAML::Node(*fallback));
    return *fallback;
  }
  const std::string t = scalar_text(key, n);
  bool v = false;
  if (!YAML::convert<bool>::decode(n, v)) fail(key, fmt::format("'{}' is not true or false", t));
  record(key, n);
  return v;
}

std::string Config::string(const std::string& key, std::optional<std::string> fallback,
                           const std::vector<std::string>& allowed) const {
  const YAML::Node n = lookup(key);
  std::string v;
  if (!n.IsDefined() || n.IsNull()) {
    if (!fallback) {
      fail(key, allowed.empty() ? std::string("missing") : fmt::format("missing; one of: {}", fmt::join(allowed, ", ")));
    }
    v = *fallback;
  } else {
    v = scalar_text(key, n);
  }
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    const std::string why = fmt::format("'{}' is not one of: {}", v, fmt::join(allowed, ", "));
    if (!fallback) fail(key, why);
    problem(key, why);
    v = *fallback;
  }
  record(key, YAML::Node(v));
  return v;
}

fs::path Config::path(const std::string& key, bool must_exist, std::optional<std::string> fallback) const {
  const std::string text = string(key, fallback);
  fs::path p(text);
  const bool from_cli = shared_->applied.count(full(key)) > 0;
  if (p.is_relative() && !from_cli) p = file_.parent_path() / p;
  p = p.lexically_normal();
  // One rule (docs/configuration.md, "Paths"): relative to where the path is written — the folder of
  // the file that holds the key, or the current directory for a value given on the command line.
  if (must_exist && !fs::exists(p))
    fail(key, fmt::format("file '{}' does not exist{}", p.string(),
                          from_cli && fs::path(text).is_relative()
                              ? fmt::format(" (a --set path is relative to the current directory, {})",
                                            fs::current_path().string())
                              : std::string()));
  return p;
}

std::vector<double> Config::quantity_list(const std::string& key, Quantity q,
                                          std::optional<std::vector<double>> fallback, Bounds bounds,
                                          double bare_factor) const {
  const YAML::Node n = lookup(key);
  std::vector<double> out;
  if (!n.IsDefined() || n.IsNull()) {
    if (!fallback) fail(key, fmt::format("missing; expected a list of {} values", quantity_name(q)));
    out = *fallback;
    record(key, YAML::Node(out));
  } else if (n.IsScalar()) {
    out.push_back(quantity(key, q, std::nullopt, bounds, bare_factor));
    return out;
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      std::string why;
      if (!n[i].IsScalar()) fail(key, fmt::format("item {} is not a single value", i + 1));
      const auto v = parse_quantity(n[i].Scalar(), q, bare_factor, &why);
      if (!v) fail(key, fmt::format("item {}: {}", i + 1, why));
      out.push_back(*v);
    }
    record(key, n);
  } else {
    fail(key, "expected a value or a list of values, not a map");
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (const auto bad = bounds.violation(out[i]); !bad.empty()) {
      fail(key, fmt::format("item {}: {:g} (SI) {}", i + 1, out[i], bad));
    }
  }
  return out;
}

std::vector<std::string> Config::string_list(const std::string& key,
                                             std::optional<std::vector<std::string>> fallback) const {
  const YAML::Node n = lookup(key);
  std::vector<std::string> out;
  if (!n.IsDefined() || n.IsNull()) {
    if (!fallback) fail(key, "missing; expected a list");
    out = *fallback;
  } else if (n.IsScalar()) {
    out.push_back(n.Scalar());
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) fail(key, fmt::format("item {} is not a single value", i + 1));
      out.push_back(n[i].Scalar());
    }
  } else {
    fail(key, "expected a list, not a map");
  }
  record(key, YAML::Node(out));
  return out;
}

std::vector<Config> Config::map_list(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "missing; expected a list of maps");
  if (!n.IsSequence()) fail(key, "expected a list of maps");
  std::vector<Config> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) fail(key, fmt::format("item {} is not a map of keys", i + 1));
    out.push_back(open(fmt::format("{}[{}]", key, i), n[i], file_));
  }
  return out;
}

Config Config::child(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "missing; expected a map of keys");
  if (!n.IsMap()) fail(key, "expected a map of keys");
  return open(key, n, file_);
}

Config Config::child_or_empty(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) {
    YAML::Node empty(YAML::NodeType::Map);
    return open(key, empty, file_);
  }
  if (!n.IsMap()) fail(key, "expected a map of keys");
  return open(key, n, file_);
}

Config Config::child_or_include(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "missing; expected a map of keys or the name of a YAML file");
  if (n.IsMap()) return open(key, n, file_);
  if (!n.IsScalar()) fail(key, "expected a map of keys or the name of a YAML file");
  fs::path p(n.Scalar());
  if (p.is_relative() && !shared_->applied.count(full(key))) p = file_.parent_path() / p;
  p = p.lexically_normal();
  if (!fs::exists(p))
    fail(key, fmt::format("file '{}' does not exist{}", p.string(),
                          shared_->applied.count(full(key)) && fs::path(n.Scalar()).is_relative()
                              ? fmt::format(" (a --set path is relative to the current directory, {})",
                                            fs::current_path().string())
                              : std::string()));
  YAML::Node inc = parse_yaml_file(p);
  if (!inc.IsMap()) fail(key, fmt::format("file '{}' must hold a YAML map of keys", p.string()));
  for (auto& d : duplicate_keys(inc, p.string(), full(key)))  // once, if the file is included twice
    if (std::find(shared_->problems.begin(), shared_->problems.end(), d) == shared_->problems.end())
      shared_->problems.push_back(std::move(d));
  return open(key, inc, p);
}

std::string Config::kind(const std::string& key) const {
  const YAML::Node& c = node_;
  if (!c.IsMap() || !c[key].IsDefined() || c[key].IsNull()) return "";
  if (c[key].IsMap()) return "map";
  if (c[key].IsSequence()) return "list";
  return "scalar";
}

void Config::finish() const {
  std::vector<std::string> problems;
  for (const auto& o : shared_->opened) {
    if (!o.node.IsMap()) continue;
    const auto& used = shared_->used[o.path];
    const auto& asked = shared_->asked[o.path];
    for (const auto& kv : o.node) {
      const std::string k = kv.first.as<std::string>();
      if (used.count(k)) continue;
      const std::string fullk = join_path(o.path, k);
      std::string msg = shared_->applied.count(fullk)
                            ? fmt::format("command line --set {}: unknown key", fullk)
                            : fmt::format("{}: key '{}': unknown key", line_of(o.file, kv.first), fullk);
      if (const std::string best = closest_key(k, asked); !best.empty()) msg += fmt::format(" (did you mean '{}'?)", best);
      problems.push_back(msg);
    }
  }
  for (const auto& [k, v] : shared_->overrides) {
    if (!shared_->applied.count(k)) problems.push_back(fmt::format("command line --set {}: no such key in this scene", k));
  }
  std::sort(problems.begin(), problems.end());
  problems.erase(std::unique(problems.begin(), problems.end()), problems.end());
  // The problems recorded while reading come first, in the order they were found.
  problems.insert(problems.begin(), shared_->problems.begin(), shared_->problems.end());
  if (!problems.empty()) throw InputError(fmt::format("{}", fmt::join(problems, "\n")));
}

std::string Config::resolved_yaml() const {
  YAML::Emitter e;
  e << shared_->resolved;
  return std::string(e.c_str()) + "\n";
}

std::string Config::resolved_yaml_of_this() const {
  YAML::Node cur = shared_->resolved;
  for (const auto& seg : split_path(path_)) {
    std::string name = seg;
    long index = -1;
    if (const auto br = name.find('['); br != std::string::npos) {
      index = std::stol(name.substr(br + 1));
      name = name.substr(0, br);
    }
    if (!cur[name].IsDefined()) return "{}\n";
    if (index < 0) {
      cur.reset(cur[name]);
    } else {
      YAML::Node seq = cur[name];
      cur.reset(seq[index]);
    }
  }
  YAML::Emitter e;
  e << cur;
  return std::string(e.c_str()) + "\n";
}

}  // namespace drillsim
