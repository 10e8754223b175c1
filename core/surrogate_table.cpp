#include "core/surrogate_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <H5Cpp.h>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/hdf5_io.hpp"
#include "core/version.hpp"

namespace drillsim {
namespace fs = std::filesystem;

namespace {
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

// Field datasets, named as in the design (unit in the name).
constexpr const char* depth_path = "/mean_cut_depth_m";
constexpr const char* depth_std_path = "/mean_cut_depth_std_m";
constexpr const char* horizontal_path = "/mean_horizontal_force_N_per_m";
constexpr const char* horizontal_std_path = "/mean_horizontal_force_std_N_per_m";

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return out;
}
}  // namespace

const char* to_string(CaseStatus s) {
  switch (s) {
    case CaseStatus::done: return "done";
    case CaseStatus::failed: return "failed";
    case CaseStatus::pending: return "pending";
  }
  return "?";
}

std::optional<CaseStatus> case_status_from(const std::string& s) {
  if (s == "done") return CaseStatus::done;
  if (s == "failed") return CaseStatus::failed;
  if (s == "pending") return CaseStatus::pending;
  return std::nullopt;
}

SurrogateTable::SurrogateTable(std::vector<TableAxis> axes) : axes_(std::move(axes)) {
  if (axes_.empty()) throw InputError("surrogate table: no axes");
  std::set<std::string> names;
  for (const auto& a : axes_) {
    if (a.name.empty()) throw InputError("surrogate table: an axis has no name");
    if (!names.insert(a.name).second) throw InputError(fmt::format("surrogate table: axis '{}' given twice", a.name));
    if (a.values.empty()) throw InputError(fmt::format("surrogate table: axis '{}' has no points", a.name));
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      if (!std::isfinite(a.values[i])) {
        throw InputError(fmt::format("surrogate table: axis '{}' point {} is not finite", a.name, i));
      }
      if (i > 0 && !(a.values[i] > a.values[i - 1])) {
        throw InputError(fmt::format("surrogate table: axis '{}' is not strictly increasing at point {} ({:g} after {:g})",
                                     a.name, i, a.values[i], a.values[i - 1]));
      }
    }
  }
  for (const char* required : {table_axis::force, table_axis::speed}) {
    if (!names.count(required)) throw InputError(fmt::format("surrogate table: no '{}' axis", required));
  }
  strides_.assign(axes_.size(), 1);
  for (std::size_t a = axes_.size() - 1; a > 0; --a) strides_[a - 1] = strides_[a] * axes_[a].size();
  const std::size_t n = strides_[0] * axes_[0].size();
  depth_.assign(n, nan_value);
  depth_std_.assign(n, nan_value);
  horizontal_.assign(n, nan_value);
  horizontal_std_.assign(n, nan_value);
  cases_.assign(n, TableCase{});
}

std::optional<std::size_t> SurrogateTable::axis_index(const std::string& name) const {
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    if (axes_[i].name == name) return i;
  }
  return std::nullopt;
}

const TableAxis& SurrogateTable::axis(const std::string& name) const {
  const auto i = axis_index(name);
  if (!i) {
    std::vector<std::string> have;
    for (const auto& a : axes_) have.push_back(a.name);
    throw InputError(fmt::format("{}: the table has no axis '{}' (it has: {})",
                                 source_name.empty() ? "surrogate table" : source_name, name, join(have, ", ")));
  }
  return axes_[*i];
}

std::size_t SurrogateTable::flat_index(const std::vector<std::size_t>& g) const {
  if (g.size() != axes_.size()) throw std::logic_error("surrogate table: grid index of the wrong rank");
  std::size_t flat = 0;
  for (std::size_t a = 0; a < g.size(); ++a) {
    if (g[a] >= axes_[a].size()) throw std::logic_error("surrogate table: grid index out of range");
    flat += g[a] * strides_[a];
  }
  return flat;
}

std::vector<std::size_t> SurrogateTable::grid_index(std::size_t flat) const {
  check_flat(flat);
  std::vector<std::size_t> g(axes_.size());
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    g[a] = flat / strides_[a];
    flat %= strides_[a];
  }
  return g;
}

void SurrogateTable::check_flat(std::size_t flat) const {
  if (flat >= cases_.size()) throw std::logic_error("surrogate table: case index out of range");
}

void SurrogateTable::set_case(std::size_t flat, const CaseValues& v, TableCase info) {
  check_flat(flat);
  info.status = CaseStatus::done;
  depth_[flat] = v.cut_depth_m;
  depth_std_[flat] = v.cut_depth_std_m;
  horizontal_[flat] = v.horizontal_force_N_per_m;
  horizontal_std_[flat] = v.horizontal_force_std_N_per_m;
  cases_[flat] = std::move(info);
}

void SurrogateTable::set_failed(std::size_t flat, TableCase info) {
  check_flat(flat);
  info.status = CaseStatus::failed;
  depth_[flat] = depth_std_[flat] = horizontal_[flat] = horizontal_std_[flat] = nan_value;
  cases_[flat] = std::move(info);
}

CaseValues SurrogateTable::values(std::size_t flat) const {
  check_flat(flat);
  return {depth_[flat], depth_std_[flat], horizontal_[flat], horizontal_std_[flat]};
}

SurrogateTable shifted_by_spread(const SurrogateTable& table, double k) {
  SurrogateTable out = table;
  for (std::size_t i = 0; i < out.cases_.size(); ++i) {
    if (out.is_missing(i)) continue;
    out.depth_[i] += k * out.depth_std_[i];
    out.horizontal_[i] += k * out.horizontal_std_[i];
  }
  out.recipe_hash = table.recipe_hash + (k < 0 ? "-" : "+") + std::to_string(std::abs(k)) + "spread";
  return out;
}

std::size_t SurrogateTable::cases_failed() const {
  std::size_t n = 0;
  for (const auto& c : cases_) n += c.status == CaseStatus::failed;
  return n;
}

std::size_t SurrogateTable::cases_missing() const {
  std::size_t n = 0;
  for (const auto& c : cases_) n += c.status != CaseStatus::done;
  return n;
}

std::string SurrogateTable::describe_point(std::size_t flat) const {
  const auto g = grid_index(flat);
  std::vector<std::string> parts;
  for (std::size_t a = 0; a < axes_.size(); ++a) parts.push_back(fmt::format("{}={:g}", axes_[a].name, axes_[a].values[g[a]]));
  return join(parts, ", ");
}

// ---- writing ---------------------------------------------------------------------------------

void SurrogateTable::write(const fs::path& file) const {
  if (axes_.empty()) throw std::logic_error("surrogate table: writing a table without axes");
  h5::Writer w(file);
  std::vector<std::string> names;
  std::vector<std::size_t> shape;
  for (const auto& a : axes_) {
    w.write("/axes/" + a.name, a.values);
    names.push_back(a.name);
    shape.push_back(a.size());
  }
  // HDF5 lists a group's members alphabetically; the axis order (the fields' dimension order) is
  // kept explicitly.
  w.attribute("/axes", "order", join(names, ","));
  w.write(depth_path, depth_, shape);
  w.write(depth_std_path, depth_std_, shape);
  w.write(horizontal_path, horizontal_, shape);
  w.write(horizontal_std_path, horizontal_std_, shape);
  for (const char* p : {depth_path, depth_std_path, horizontal_path, horizontal_std_path}) {
    w.attribute(p, "dimensions", join(names, ","));
  }

  const std::size_t n = cases_.size();
  std::vector<std::string> status(n), reason(n);
  std::vector<double> wall(n);
  std::vector<std::int64_t> tensile(n), shear(n), grid;
  std::size_t n_seeds = 0;
  for (const auto& c : cases_) n_seeds = std::max(n_seeds, c.seeds.size());
  std::vector<std::int64_t> seeds(n * n_seeds, -1);  // -1: no seed in that slot
  grid.reserve(n * axes_.size());
  for (std::size_t i = 0; i < n; ++i) {
    status[i] = to_string(cases_[i].status);
    reason[i] = cases_[i].failure_reason;
    wall[i] = cases_[i].wall_seconds;
    tensile[i] = cases_[i].tensile_cracks;
    shear[i] = cases_[i].shear_cracks;
    for (std::size_t s = 0; s < cases_[i].seeds.size(); ++s) seeds[i * n_seeds + s] = static_cast<std::int64_t>(cases_[i].seeds[s]);
    for (auto g : grid_index(i)) grid.push_back(static_cast<std::int64_t>(g));
  }
  w.write_strings("/cases/status", status);
  w.write_strings("/cases/failure_reason", reason);
  w.write("/cases/wall_seconds", wall);
  w.write_int("/cases/tensile_cracks", tensile);
  w.write_int("/cases/shear_cracks", shear);
  w.write_int("/cases/seeds", seeds, {n, n_seeds});
  w.write_int("/cases/grid_index", grid, {n, axes_.size()});
  // Only a table made with adaptive seeds says why each point stopped adding them (the files of
  // fixed-seed tables stay as they were).
  std::vector<std::string> seed_stop(n);
  bool any_seed_stop = false;
  for (std::size_t i = 0; i < n; ++i) {
    seed_stop[i] = cases_[i].seed_stop;
    any_seed_stop = any_seed_stop || !seed_stop[i].empty();
  }
  if (any_seed_stop) w.write_strings("/cases/seed_stop", seed_stop);
  std::vector<std::string> notes(n);
  bool any_note = false;
  for (std::size_t i = 0; i < n; ++i) {
    notes[i] = cases_[i].note;
    any_note = any_note || !notes[i].empty();
  }
  if (any_note) w.write_strings("/cases/note", notes);
  if (scratch_source) {
    // [depth, the axes after force]: the scratches' own grid.
    const ScratchSource& src = *scratch_source;
    std::vector<std::size_t> sshape{src.depth_m.size()};
    std::vector<std::string> snames{"depth_m"};
    for (std::size_t a = 1; a < axes_.size(); ++a) {
      sshape.push_back(axes_[a].size());
      snames.push_back(axes_[a].name);
    }
    w.write("/scratch/depth_m", src.depth_m);
    w.write("/scratch/mean_thrust_N_per_m", src.thrust_N_per_m, sshape);
    w.write("/scratch/mean_thrust_std_N_per_m", src.thrust_std_N_per_m, sshape);
    w.write("/scratch/mean_horizontal_force_N_per_m", src.horizontal_force_N_per_m, sshape);
    w.write("/scratch/mean_horizontal_force_std_N_per_m", src.horizontal_force_std_N_per_m, sshape);
    w.attribute("/scratch/mean_thrust_N_per_m", "dimensions", join(snames, ","));
    const std::vector<std::size_t> cshape(sshape.begin() + 1, sshape.end());  // per column
    w.write_int("/scratch/pooled", src.pooled, cshape);
    w.write("/scratch/knot_thrust_min_N_per_m", src.knot_thrust_min_N_per_m, cshape);
    w.write("/scratch/knot_thrust_max_N_per_m", src.knot_thrust_max_N_per_m, cshape);
    w.attribute("/scratch/depth_m", "below_shallowest", src.below_shallowest_rule);
    w.attribute("/", "made_from", std::string("scratches (depth control), inverted"));
  }

  w.attribute("/", "kind", std::string(surrogate_table_kind));
  w.attribute("/", "format_version", surrogate_table_format_version);
  w.attribute("/", "recipe", recipe);
  w.attribute("/", "recipe_hash", recipe_hash.empty() ? drillsim::recipe_hash(recipe) : recipe_hash);
  w.attribute("/", "drillsim_version", drillsim_version.empty() ? version() : drillsim_version);
  w.attribute("/", "git_revision", git_revision.empty() ? drillsim::git_revision() : git_revision);
  w.attribute("/", "created_at", created_at.empty() ? utc_timestamp() : created_at);
  if (!code_version.empty()) w.attribute("/", "code_version", code_version);
  if (!reproduced_by.empty()) {
    std::string list;
    for (const std::string& v : reproduced_by) list += (list.empty() ? "" : ", ") + v;
    w.attribute("/", "reproduced_by_code_versions", list);
  }
  w.attribute("/", "cases_failed", static_cast<std::int64_t>(cases_failed()));
  w.attribute("/", "cases_missing", static_cast<std::int64_t>(cases_missing()));
  w.commit();
}

// ---- reading ---------------------------------------------------------------------------------

SurrogateTable SurrogateTable::read(const fs::path& file) {
  try {
    return read_checked(file);
  } catch (const H5::Exception& e) {
    throw InputError(fmt::format("{}: not a usable surrogate table: HDF5 could not read it ({} {})", file.string(),
                                 e.getFuncName(), e.getDetailMsg()));
  }
}

SurrogateTable SurrogateTable::read_checked(const fs::path& file) {
  const h5::Reader r(file);
  const std::string name = file.string();
  auto bad = [&](const std::string& what) { return InputError(fmt::format("{}: not a usable surrogate table: {}", name, what)); };
  if (!r.has_attribute("/", "kind") || r.attribute_string("/", "kind") != surrogate_table_kind) {
    throw bad("its 'kind' attribute is not 'surrogate_table'");
  }
  if (!r.exists("/axes")) throw bad("no /axes group");

  std::vector<std::string> order;
  if (r.has_attribute("/axes", "order")) {
    order = split(r.attribute_string("/axes", "order"), ',');
  } else {
    // Older or hand-made files: the standard axes in the design's order, then any others.
    for (const char* s : {table_axis::force, table_axis::speed, table_axis::bhp}) {
      if (r.exists(std::string("/axes/") + s)) order.push_back(s);
    }
    for (const auto& a : r.list("/axes")) {
      if (a != table_axis::force && a != table_axis::speed && a != table_axis::bhp) order.push_back(a);
    }
  }
  std::vector<TableAxis> axes;
  std::vector<std::size_t> shape;
  for (const auto& a : order) {
    if (!r.exists("/axes/" + a)) throw bad(fmt::format("the axis order names '{}' but /axes/{} is absent", a, a));
    axes.push_back({a, r.read("/axes/" + a)});
    shape.push_back(axes.back().size());
  }
  SurrogateTable t;
  try {
    t = SurrogateTable(std::move(axes));
  } catch (const InputError& e) {
    throw bad(e.what());
  }
  t.source_name = name;

  auto field = [&](const char* path) {
    std::vector<std::size_t> s;
    std::vector<double> v = r.read(path, &s);
    if (s != shape) {
      std::string got, want;
      for (auto x : s) got += (got.empty() ? "" : " x ") + std::to_string(x);
      for (auto x : shape) want += (want.empty() ? "" : " x ") + std::to_string(x);
      throw bad(fmt::format("{} has shape [{}], the axes make [{}]", path, got, want));
    }
    return v;
  };
  t.depth_ = field(depth_path);
  t.depth_std_ = field(depth_std_path);
  t.horizontal_ = field(horizontal_path);
  t.horizontal_std_ = field(horizontal_std_path);

  if (r.exists("/scratch/depth_m")) {
    ScratchSource src;
    src.depth_m = r.read("/scratch/depth_m");
    std::vector<std::size_t> sshape{src.depth_m.size()};
    sshape.insert(sshape.end(), shape.begin() + 1, shape.end());
    auto sfield = [&](const char* path) {
      std::vector<std::size_t> s;
      std::vector<double> v = r.read(path, &s);
      if (s != sshape) throw bad(fmt::format("{} does not have the shape of /scratch/depth_m and the axes after force", path));
      return v;
    };
    src.thrust_N_per_m = sfield("/scratch/mean_thrust_N_per_m");
    src.thrust_std_N_per_m = sfield("/scratch/mean_thrust_std_N_per_m");
    src.horizontal_force_N_per_m = sfield("/scratch/mean_horizontal_force_N_per_m");
    src.horizontal_force_std_N_per_m = sfield("/scratch/mean_horizontal_force_std_N_per_m");
    if (r.exists("/scratch/pooled")) src.pooled = r.read<std::int64_t>("/scratch/pooled");
    if (r.has_attribute("/scratch/depth_m", "below_shallowest"))
      src.below_shallowest_rule = r.attribute_string("/scratch/depth_m", "below_shallowest");
    if (r.exists("/scratch/knot_thrust_min_N_per_m")) {
      src.knot_thrust_min_N_per_m = r.read("/scratch/knot_thrust_min_N_per_m");
      src.knot_thrust_max_N_per_m = r.read("/scratch/knot_thrust_max_N_per_m");
    }
    t.scratch_source = std::move(src);
  }
  const std::size_t n = t.cases_.size();
  if (r.exists("/cases/status")) {
    const auto status = r.read_strings("/cases/status");
    if (status.size() != n) throw bad(fmt::format("/cases/status has {} entries for {} grid points", status.size(), n));
    const auto reason = r.exists("/cases/failure_reason") ? r.read_strings("/cases/failure_reason") : std::vector<std::string>(n);
    const auto wall = r.exists("/cases/wall_seconds") ? r.read("/cases/wall_seconds") : std::vector<double>(n, 0.0);
    const auto tensile = r.exists("/cases/tensile_cracks") ? r.read<std::int64_t>("/cases/tensile_cracks") : std::vector<std::int64_t>(n, 0);
    const auto shear = r.exists("/cases/shear_cracks") ? r.read<std::int64_t>("/cases/shear_cracks") : std::vector<std::int64_t>(n, 0);
    std::vector<std::size_t> seed_shape;
    const auto seeds = r.exists("/cases/seeds") ? r.read<std::int64_t>("/cases/seeds", &seed_shape) : std::vector<std::int64_t>{};
    const std::size_t n_seeds = seed_shape.size() == 2 ? seed_shape[1] : 0;
    const auto seed_stop = r.exists("/cases/seed_stop") ? r.read_strings("/cases/seed_stop") : std::vector<std::string>(n);
    const auto notes = r.exists("/cases/note") ? r.read_strings("/cases/note") : std::vector<std::string>(n);
    if (seed_stop.size() != n || notes.size() != n || reason.size() != n || wall.size() != n || tensile.size() != n || shear.size() != n ||
        (n_seeds > 0 && seed_shape[0] != n)) {
      throw bad("the /cases datasets do not all have one entry per grid point");
    }
    for (std::size_t i = 0; i < n; ++i) {
      const auto st = case_status_from(status[i]);
      if (!st) throw bad(fmt::format("/cases/status[{}] is '{}' (expected done, failed or pending)", i, status[i]));
      TableCase& c = t.cases_[i];
      c.status = *st;
      c.failure_reason = reason[i];
      c.wall_seconds = wall[i];
      c.tensile_cracks = tensile[i];
      c.shear_cracks = shear[i];
      c.seed_stop = seed_stop[i];
      c.note = notes[i];
      for (std::size_t s = 0; s < n_seeds; ++s) {
        const auto v = seeds[i * n_seeds + s];
        // -1 pads a short row; any other value is a seed (those of 2^63 and up read back negative).
        if (v != -1) c.seeds.push_back(static_cast<std::uint64_t>(v));
      }
    }
  } else {
    // No case records: a point is done when its values are finite.
    for (std::size_t i = 0; i < n; ++i) {
      t.cases_[i].status = std::isfinite(t.depth_[i]) && std::isfinite(t.horizontal_[i]) ? CaseStatus::done : CaseStatus::failed;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (t.cases_[i].status == CaseStatus::done && !(std::isfinite(t.depth_[i]) && std::isfinite(t.horizontal_[i]))) {
      throw bad(fmt::format("case {} ({}) is marked done but its values are not finite", i, t.describe_point(i)));
    }
    if (t.cases_[i].status != CaseStatus::done) {
      t.depth_[i] = t.depth_std_[i] = t.horizontal_[i] = t.horizontal_std_[i] = nan_value;
    }
  }
  // Values no cutter can have (decision 31, docs/surrogate_table.md "Plausible values"): a table of
  // them is refused here, before it drives a bit model to an ROP of 1e34 m/h.
  struct Range {
    const char* what;
    const std::vector<double>* values;
    double lo, hi;
    const char* unit;
  };
  const Range ranges[] = {
      {"mean cut depth", &t.depth_, -plausible_depth_m, plausible_depth_m, "m"},
      {"cut depth spread (std)", &t.depth_std_, 0.0, plausible_depth_m, "m"},
      {"mean horizontal force", &t.horizontal_, -plausible_force_N_per_m, plausible_force_N_per_m, "N/m"},
      {"horizontal force spread (std)", &t.horizontal_std_, 0.0, plausible_force_N_per_m, "N/m"}};
  for (const Range& g : ranges) {
    std::size_t bad_count = 0, first = n;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = (*g.values)[i];
      if (t.cases_[i].status == CaseStatus::done && std::isfinite(v) && (v < g.lo || v > g.hi)) {
        if (first == n) first = i;
        ++bad_count;
      }
    }
    if (bad_count > 0)
      throw bad(fmt::format("{} of its {} grid points have a {} outside the plausible range [{:g}, {:g}] {}; the first, "
                            "case {} ({}), has {:g} {} (docs/surrogate_table.md, \"Plausible values\")",
                            bad_count, n, g.what, g.lo, g.hi, g.unit, first, t.describe_point(first),
                            (*g.values)[first], g.unit));
  }
  auto attr = [&](const char* a) { return r.has_attribute("/", a) ? r.attribute_string("/", a) : std::string(); };
  t.recipe = attr("recipe");
  t.recipe_hash = attr("recipe_hash");
  t.drillsim_version = attr("drillsim_version");
  t.git_revision = attr("git_revision");
  t.created_at = attr("created_at");
  t.code_version = attr("code_version");
  {  // "v1, v2, ...": the versions that re-ran cases of it with the same bits
    std::string list = attr("reproduced_by_code_versions"), item;
    for (char ch : list + ",") {
      if (ch == ',') {
        if (!item.empty()) t.reproduced_by.push_back(item);
        item.clear();
      } else if (ch != ' ') {
        item += ch;
      }
    }
  }
  return t;
}

bool SurrogateTable::made_or_reproduced_by(std::string_view v) const {
  if (v.empty()) return false;
  if (code_version == v) return true;
  return std::find(reproduced_by.begin(), reproduced_by.end(), v) != reproduced_by.end();
}

}  // namespace drillsim
