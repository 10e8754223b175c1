#pragma once
// Reads a material map (configs/materials/*.yaml) into a Material. Values take units.
#include "core/config.hpp"
#include "cutter_dem/material/material.hpp"

namespace drillsim::dem {
Material read_material(const Config& c);
}  // namespace drillsim::dem
