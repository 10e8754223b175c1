#pragma once
// YAML -> the bit model's plain structs (options, tables, layouts, operating points), at the edge.
//
//   table: ../../tables/carthage_coarse.h5         one table for every cutter, or
//   tables: [{file: a.h5, back_rake: 15 deg}, {file: b.h5, back_rake: 25 deg}]
//   table_axes: {amplitude_N_per_m: 0}             pins axes beyond force, speed and BHP
//   model: {rings: default, interpolation: multilinear, clamp: false, low_speed: clamp,
//           load_share: equal, settle: true, overload_force_per_width: 1.5 MN/m}
// `rings` takes a preset (coarse 50, default 150, fine 600) or a number.
// `interval: {spread_k: 1, interpolation: true}` (default) or `interval: none`: the figures' interval
// from the table's standard errors and its interpolation error (figure_interval.hpp).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bit_model/bit_model.hpp"
#include "bit_model/bit_notes.hpp"
#include "bit_model/figure_interval.hpp"
#include "core/config.hpp"

namespace drillsim::bit {

struct ModelSettings {
  BitModelOptions options;
  bool settle = true;                 // also compute the settled share
  std::string rings_preset;           // "coarse", "default", "fine" or "custom"
  IntervalOptions interval;           // `interval`: the seed spread and interpolation error as an interval
};

ModelSettings read_model_settings(const Config& model);
/// `interval` of a `model:` map (`none`, or `{spread_k, interpolation}`).
IntervalOptions read_interval_options(const Config& model);
/// A table a scene names, not yet read: its file, the back rake it stands for, the values that pin
/// its axes beyond force, speed and BHP, and where the scene names it ("file:line: key '...'").
struct TableRef {
  std::filesystem::path file;
  std::optional<double> back_rake;  // rad
  std::map<std::string, double> pins;
  std::string where;
};

/// The tables named under `table` / `tables` (and `table_axes`), files not yet read. With
/// `must_exist` a missing file is an error now. With `default_table`, a scene that names neither
/// reads that file (the bit scene's shipped DEM table, decision 73); without it `table` is required.
std::vector<TableRef> read_table_refs(const Config& root, bool must_exist = true,
                                      std::optional<std::string> default_table = std::nullopt);
/// Reads the tables and pins their extra axes; a bad file is an InputError naming `ref.where`.
std::vector<TableSpec> load_table_specs(const std::vector<TableRef>& refs, InterpolationOptions pin_options);
/// Both at once: every table read and checked now.
std::vector<TableSpec> read_table_specs(const Config& root, InterpolationOptions pin_options,
                                        std::optional<std::string> default_table = std::nullopt);
/// True when the two paths name the same file (after resolving `.`, `..` and links where they exist).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

/// One entry of `compare_tables` (bit and drill scenes, decision 117): a table made under another stated
/// modelling choice — the label says which, e.g. "debris kept" — evaluated at the scene's point beside
/// the scene's own table, so that the report shows how far that choice moves the figures.
struct ComparedTable {
  std::string label;
  TableRef ref;  // the same back rake and pins as the scene's own table
};
/// `compare_tables: [{label, table}, ...]` of `root`, against the scene's own tables `own` (one table
/// only). Checked now: the file exists, is not the scene's own, and the label is set and unique.
std::vector<ComparedTable> read_compared_tables(const Config& root, const std::vector<TableRef>& own);

/// The rock's strength for the plausibility figures (`rock: {ucs: 100 MPa, friction_angle: 30 deg}`;
/// an empty map: no UCS, those figures are n/a).
RockStrength read_rock_strength(const Config& rock);
/// The ring count of a preset name; nothing for an unknown name.
std::optional<std::size_t> ring_preset(const std::string& name);

}  // namespace drillsim::bit
