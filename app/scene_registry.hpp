#pragma once
// The scene kinds drillsim knows, by their `scene:` name.
#include <string>
#include <vector>

#include "app/scene.hpp"

namespace drillsim::app {
/// The factory for a kind, or nullptr.
SceneFactory find_scene_factory(const std::string& kind);
/// The known kinds, for messages and help.
std::vector<std::string> scene_kinds();
}  // namespace drillsim::app
