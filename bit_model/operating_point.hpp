#pragma once
// Everything the bit model says about one operating point: the as-loaded share with its stability
// figures, and (when asked) the settled share with its own, plus overloaded cutters.
#include <vector>

#include "bit_model/bit_model.hpp"
#include "bit_model/settled_share.hpp"
#include "bit_model/stability.hpp"

namespace drillsim::bit {

struct PointReport {
  OperatingPoint op;
  BitState loaded;
  StabilityReport loaded_stability;
  bool has_settled = false;
  SettleResult settle;
  BitState settled;
  StabilityReport settled_stability;
  std::vector<std::size_t> overloaded_cutters;  // settled f_i above the overload limit
  double max_settled_force_per_width = 0;       // N/m
  TableQueryCounts counts;                      // both evaluations together
};

PointReport analyse_operating_point(BitModel& model, const OperatingPoint& op, bool settle,
                                    const std::vector<double>* settled_start = nullptr);

}  // namespace drillsim::bit
