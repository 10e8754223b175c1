#pragma once
// The surrogate table: the contract between the single-cutter DEM (which fills it) and the bit
// model (which reads it). See docs/surrogate_table.md and design/README.md ("The surrogate table").
//
// A table is a grid over named axes (always force per unit width and cutter speed, usually BHP, and
// optionally further axes such as an oscillation amplitude and frequency for VARD tables). At every
// grid point (a "case" of the sweep) it holds the mean cut depth and mean horizontal force per unit
// width with their spreads, and the case's own account (status, seeds, wall time, crack counts,
// failure reason). The fields are stored row-major over the axes in their listed order, so the
// standard table is [nF, nV, nP] as the design writes it.
//
// Points of failed (or not yet computed) cases hold NaN in every field; readers refuse or flag any
// query that touches them (see table_interpolation.hpp). Writing goes through h5::Writer, so a table
// file is either complete or absent, never half-written.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace drillsim {

/// Standard axis names (the unit is part of the name, as in every drillsim output).
namespace table_axis {
inline constexpr const char* force = "force_N_per_m";    // vertical force per unit cutter width (N/m)
inline constexpr const char* speed = "speed_m_per_s";    // horizontal cutter speed (m/s)
inline constexpr const char* bhp = "bhp_Pa";             // bottomhole pressure on the rock surface (Pa)
}  // namespace table_axis

/// The plausible range of a table's values, checked when a table file is read (decision 31): a
/// depth of cut within ±0.1 m (four times the largest PDC cutter, 25 mm; twice the deepest DEM
/// specimen) and a horizontal force within ±1 GN/m (the DEM's are 1e4–1e6 N/m); spreads within
/// [0, the same]. Negative depths are allowed (a point where the cutter rode on the rock).
inline constexpr double plausible_depth_m = 0.1;
inline constexpr double plausible_force_N_per_m = 1e9;

/// One axis of a table: a name with its unit and strictly increasing grid values (at least one).
struct TableAxis {
  std::string name;
  std::vector<double> values;
  std::size_t size() const { return values.size(); }
  double min() const { return values.front(); }
  double max() const { return values.back(); }
};

enum class CaseStatus { done, failed, pending };
const char* to_string(CaseStatus s);
/// Parses "done", "failed", "pending"; nothing for anything else.
std::optional<CaseStatus> case_status_from(const std::string& s);

/// What the sweep recorded about one grid point.
struct TableCase {
  CaseStatus status = CaseStatus::pending;
  std::vector<std::uint64_t> seeds;  // specimen seeds used (one per realisation)
  double wall_seconds = 0.0;         // cost of the case (s)
  std::int64_t tensile_cracks = 0;   // mean number of bonds broken in tension
  std::int64_t shear_cracks = 0;     // mean number of bonds broken in shear
  std::string failure_reason;        // why it failed (empty when done)
  std::string seed_stop = {};        // adaptive seeds: "tolerance met" or "maximum reached"; empty: a fixed list
  std::string note = {};             // what a reader should know of a done value (a table made from scratches:
                                     // "the origin's line" below its shallowest scratch); empty: nothing
};

/// The four fields a case provides (SI; NaN where the case is missing).
struct CaseValues {
  double cut_depth_m = 0.0;
  double cut_depth_std_m = 0.0;
  double horizontal_force_N_per_m = 0.0;
  double horizontal_force_std_N_per_m = 0.0;
};

/// The scratches a table was made from (a table made from scratches, decision 102; absent for a
/// table of force-controlled cuts): the depth axis, and over [depth, the table's axes after force]
/// (row-major, NaN where a scratch failed) each scratch's mean thrust and horizontal force with
/// their standard errors, and per column (the table's axes after force) how many scratches the
/// monotone regression pooled. Stored under /scratch.
struct ScratchSource {
  std::vector<double> depth_m;
  std::vector<double> thrust_N_per_m, thrust_std_N_per_m, horizontal_force_N_per_m, horizontal_force_std_N_per_m;
  std::vector<std::int64_t> pooled;
  // Per column: the thrust of the shallowest and of the deepest knot after the monotone regression
  // (N/m; NaN where the column has none). Below the first the table is the origin's line; above the
  // second it holds the deepest knot's values (both noted on the cases; cutter_table.hpp counts them).
  std::vector<double> knot_thrust_min_N_per_m, knot_thrust_max_N_per_m;
  std::string below_shallowest_rule;  // how the table goes below the shallowest knot: "extend" or "origin"
};

class SurrogateTable;
/// The same table with every done case's mean depth and horizontal force moved by k of its own
/// spreads (depth + k·depth_std, F_h + k·F_h_std; spreads kept): a "low" (k < 0) or "high" (k > 0)
/// realisation of the table for carrying the seed spread to the bit and the string (issue #13 item
/// 4). Missing cases stay missing. Its recipe hash says the shift, so no cache mistakes it for the
/// table itself.
SurrogateTable shifted_by_spread(const SurrogateTable& table, double k);

class SurrogateTable {
 public:
  SurrogateTable() = default;
  /// An empty table over `axes` (every case pending, every field NaN). Throws InputError when an
  /// axis is empty, not strictly increasing, not finite, or named twice, or when the force or speed
  /// axis is absent.
  explicit SurrogateTable(std::vector<TableAxis> axes);

  // ---- shape ---------------------------------------------------------------------------------
  const std::vector<TableAxis>& axes() const { return axes_; }
  std::size_t axis_count() const { return axes_.size(); }
  /// Index of a named axis, or nothing when the table has no such axis.
  std::optional<std::size_t> axis_index(const std::string& name) const;
  bool has_axis(const std::string& name) const { return axis_index(name).has_value(); }
  const TableAxis& axis(const std::string& name) const;  // throws InputError naming the table
  std::size_t case_count() const { return cases_.size(); }
  /// Row-major flat index of a grid point and back.
  std::size_t flat_index(const std::vector<std::size_t>& grid_index) const;
  std::vector<std::size_t> grid_index(std::size_t flat) const;
  /// Distance in the flat array between neighbours along an axis.
  std::size_t stride(std::size_t axis) const { return strides_[axis]; }

  // ---- cases ---------------------------------------------------------------------------------
  /// Records a finished case (status done) with its values.
  void set_case(std::size_t flat, const CaseValues& v, TableCase info);
  /// Records a failed case: its fields become NaN and readers will refuse or flag it.
  void set_failed(std::size_t flat, TableCase info);
  const TableCase& case_info(std::size_t flat) const { return cases_[flat]; }
  CaseValues values(std::size_t flat) const;
  bool is_missing(std::size_t flat) const { return cases_[flat].status != CaseStatus::done; }
  std::size_t cases_failed() const;   // status failed
  std::size_t cases_missing() const;  // failed or pending
  /// "force_N_per_m=1e+06, speed_m_per_s=2, bhp_Pa=0" for messages.
  std::string describe_point(std::size_t flat) const;

  // ---- fields (flat, row-major; NaN at missing cases) ----------------------------------------
  const std::vector<double>& cut_depth() const { return depth_; }
  const std::vector<double>& cut_depth_std() const { return depth_std_; }
  const std::vector<double>& horizontal_force() const { return horizontal_; }
  const std::vector<double>& horizontal_force_std() const { return horizontal_std_; }

  // ---- provenance ----------------------------------------------------------------------------
  std::string recipe;            // the resolved recipe (material, cutter, fidelity, grid) as YAML text
  std::string recipe_hash;       // recipe_hash(recipe) unless the maker states another
  std::string drillsim_version;  // of the program that made the table (set on write when empty)
  std::string git_revision;      // idem
  std::string code_version;      // of the code that made the cases (the DEM's cut_code_version; "" if unknown)
  // Later DEM code versions that re-ran some of its cases and got the same bits (bench/tables/
  // check_reproduction.py; decision 113): a reuse under one of them need not say the code differs.
  std::vector<std::string> reproduced_by;
  /// True when `v` made the cases or reproduced them (code_version or one of reproduced_by).
  bool made_or_reproduced_by(std::string_view v) const;
  std::string created_at;        // UTC time of making (set on write when empty)
  std::string source_name;       // file it was read from, for messages ("" when made in memory)
  std::optional<ScratchSource> scratch_source;  // what a table made from scratches was inverted from

  // ---- files ---------------------------------------------------------------------------------
  /// Writes the table in the design's HDF5 format, atomically (h5::Writer).
  void write(const std::filesystem::path& file) const;
  /// Reads and checks a table. Throws InputError naming the file when it is not a surrogate table,
  /// an axis is malformed, or a field's shape does not match the axes.
  static SurrogateTable read(const std::filesystem::path& file);

 private:
  friend SurrogateTable shifted_by_spread(const SurrogateTable& table, double k);
  void check_flat(std::size_t flat) const;
  static SurrogateTable read_checked(const std::filesystem::path& file);
  std::vector<TableAxis> axes_;
  std::vector<std::size_t> strides_;
  std::vector<double> depth_, depth_std_, horizontal_, horizontal_std_;
  std::vector<TableCase> cases_;
};

/// The `kind` attribute of a surrogate table file ("/" attribute), used by `drillsim info`.
inline constexpr const char* surrogate_table_kind = "surrogate_table";
/// Format version written into every table ("/" attribute `format_version`).
inline constexpr std::int64_t surrogate_table_format_version = 1;

}  // namespace drillsim
