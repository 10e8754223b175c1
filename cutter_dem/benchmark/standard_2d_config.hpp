#pragma once
// Reads the `dem_benchmark` scene's keys into plain structs (the only place that sees YAML).
#include <filesystem>

#include "core/config.hpp"
#include "cutter_dem/benchmark/standard_2d.hpp"

namespace drillsim::dem {

struct Standard2dRun {
  std::filesystem::path packing;  // x y r per line, .gz or plain
  long steps = 10000;
  Standard2dParameters parameters;
};

Standard2dRun read_standard_2d_run(const Config& root);

}  // namespace drillsim::dem
