#pragma once
// What made a surrogate table: the DEM (a sweep of cutting simulations) or a stated cutter law (the
// synthetic tables of core/synthetic_table.hpp, for tests and for users who state a law). Figures
// made from a synthetic table answer "what would this law give", not "what does this rock give":
// every output made from one says so in its first line (issue #13 item 7, decision 73).
#include <string>
#include <vector>

#include "core/surrogate_table.hpp"

namespace drillsim::bit {

enum class TableKind { dem, synthetic };

/// The DEM table bit and drill scenes read when a scene names none, relative to the source tree
/// (app/scenes/bit_scene.cpp, default_bit_table; decisions 106, 116). Said by the synthetic warning.
inline constexpr const char* kDefaultDemTable = "tables/carthage_scratch_fine_side_flow.h5";

/// A synthetic table's recipe starts with `kind: synthetic` (make_synthetic_table); any other
/// recipe is a DEM sweep's.
TableKind table_kind(const SurrogateTable& table);
/// "dem" or "synthetic" (the summary's `table_kind`).
const char* to_string(TableKind kind);
/// "synthetic" when any of the tables is synthetic, else "dem".
TableKind tables_kind(const std::vector<const SurrogateTable*>& tables);
/// The sentence a report's first line and the summary's `warnings` carry for a synthetic table.
std::string synthetic_table_warning(const std::string& table_name);

}  // namespace drillsim::bit
