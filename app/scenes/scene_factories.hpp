#pragma once
// The factories of the scene kinds, one per file in app/scenes/.
#include <memory>

#include "app/scene.hpp"

namespace drillsim::app {
}  // namespace drillsim::app
