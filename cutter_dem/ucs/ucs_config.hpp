#pragma once
// Reads a `ucs` (or `calibrate`) scene's material and test settings into plain structs.
// Fidelity presets (coarse/default/fine) set the timestep safety and the platen speed; any value
// given directly wins over the preset.
#include "core/config.hpp"
#include "cutter_dem/material/material.hpp"
#include "cutter_dem/ucs/ucs_settings.hpp"

namespace drillsim::dem {

struct UcsScene {
  Material material;
  UcsSettings test;
  std::string fidelity = "default";
};

UcsScene read_ucs_scene(const Config& root);

}  // namespace drillsim::dem
