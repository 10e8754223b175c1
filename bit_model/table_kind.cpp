#include "bit_model/table_kind.hpp"

#include <fmt/format.h>

namespace drillsim::bit {

TableKind table_kind(const SurrogateTable& table) {
  return table.recipe.rfind("kind: synthetic", 0) == 0 ? TableKind::synthetic : TableKind::dem;
}

const char* to_string(TableKind kind) { return kind == TableKind::synthetic ? "synthetic" : "dem"; }

TableKind tables_kind(const std::vector<const SurrogateTable*>& tables) {
  for (const SurrogateTable* t : tables)
    if (t && table_kind(*t) == TableKind::synthetic) return TableKind::synthetic;
  return TableKind::dem;
}

std::string synthetic_table_warning(const std::string& table_name) {
  return fmt::format("SYNTHETIC table ({}): the figures follow a stated cutter law, not the DEM; for a rock's "
                     "answer use a DEM table (the default: {})",
                     table_name.empty() ? "made in memory" : table_name, kDefaultDemTable);
}

}  // namespace drillsim::bit
