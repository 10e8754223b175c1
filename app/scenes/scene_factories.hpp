#pragma once
// The factories of the scene kinds, one per file in app/scenes/.
#include <filesystem>
#include <memory>

#include "app/scene.hpp"

namespace drillsim::app {
std::unique_ptr<Scene> make_drill_scene(const Config& root);
std::unique_ptr<Scene> make_dem_benchmark_scene(const Config& root);
std::unique_ptr<Scene> make_ucs_scene(const Config& root);
std::unique_ptr<Scene> make_calibrate_scene(const Config& root);
std::unique_ptr<Scene> make_bit_scene(const Config& root);
/// The table a bit scene reads when it names none: the shipped DEM table of Carthage limestone,
/// tables/carthage_scratch_fine_side_flow.h5 of this checkout (made by
/// configs/scenes/table_carthage_scratch_fine_side_flow.yaml, decisions 103, 106 and 116).
std::filesystem::path default_bit_table();
std::unique_ptr<Scene> make_synthetic_table_scene(const Config& root);
std::unique_ptr<Scene> make_cut_scene(const Config& root);
std::unique_ptr<Scene> make_table_scene(const Config& root);
std::unique_ptr<Scene> make_scratch_scene(const Config& root);
std::unique_ptr<Scene> make_brazilian_scene(const Config& root);
std::unique_ptr<Scene> make_toughness_scene(const Config& root);
}  // namespace drillsim::app
