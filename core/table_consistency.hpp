#pragma once
// Physical consistency of a surrogate table: mean cut depth must not fall as the force rises, nor
// rise as the bottomhole pressure rises. Neighbouring grid points are compared along each of those
// axes; a change against the expected trend larger than the combined standard error of the two
// means (sqrt(s1² + s2²), from the *_std fields) is a violation. Changes within the standard error
// are noise and are not reported. Missing cases are skipped. `drillsim info` prints the report.
#include <cstddef>
#include <string>
#include <vector>

#include "core/surrogate_table.hpp"

namespace drillsim {

struct ConsistencyViolation {
  std::string law;             // "cut depth falls as force rises", "cut depth rises as BHP rises"
  std::size_t from_case = 0;   // flat index of the lower grid point along the axis
  std::size_t to_case = 0;     // flat index of its neighbour above
  double change_m = 0.0;       // depth(to) - depth(from)
  double standard_error_m = 0.0;
};

struct ConsistencyReport {
  std::size_t pairs_checked = 0;
  std::vector<ConsistencyViolation> violations;
  bool ok() const { return violations.empty(); }
};

ConsistencyReport check_table_consistency(const SurrogateTable& table);

}  // namespace drillsim
