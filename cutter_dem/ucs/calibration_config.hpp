#pragma once
// Reading a `calibrate` scene, and writing what it found (summary keys, a material file).
#include <string>

#include "core/config.hpp"
#include "core/summary.hpp"
#include "cutter_dem/ucs/calibration.hpp"
#include "cutter_dem/ucs/ucs_config.hpp"

namespace drillsim::dem {

struct CalibrationScene {
  UcsScene ucs;
  CalibrationTargets targets;
};

CalibrationScene read_calibration_scene(const Config& root);
void fill_calibration_summary(Summary& s, const CalibrationResult& r, const CalibrationTargets& t);
/// The material as a YAML file in the format of configs/materials/.
std::string material_yaml(const Material& m);

}  // namespace drillsim::dem
