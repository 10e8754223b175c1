#include "app/info_printers.hpp"

namespace drillsim::app {
bool print_specialised_info(const h5::Reader& reader) {
  if (!reader.has_attribute("/", "kind")) return false;
  // Known kinds are added here as their modules land (surrogate_table: the table sweep).
  return false;
}
}  // namespace drillsim::app
