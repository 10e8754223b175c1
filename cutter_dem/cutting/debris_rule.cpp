#include "cutter_dem/cutting/debris_rule.hpp"

#include <cmath>
#include <stdexcept>

namespace drillsim::dem::cutting {

const char* debris_rule_name(DebrisRule r) {
  switch (r) {
    case DebrisRule::keep: return "keep";
    case DebrisRule::junk_slot: return "junk_slot";
    case DebrisRule::above_surface: return "above_surface";
    case DebrisRule::side_flow: return "side_flow";
  }
  return "keep";
}

DebrisRule debris_rule_from(const std::string& name) {
  if (name == "keep") return DebrisRule::keep;
  if (name == "junk_slot") return DebrisRule::junk_slot;
  if (name == "above_surface") return DebrisRule::above_surface;
  if (name == "side_flow") return DebrisRule::side_flow;
  throw std::invalid_argument("unknown debris rule '" + name + "'");
}

double SideFlow::cap_height() const { return 0.5 * cutter_width * std::tan(repose_angle); }

std::vector<std::size_t> debris_to_remove(DebrisRule rule, const Particles& p, const std::vector<int>& intact,
                                          const DebrisFrame& at) {
  std::vector<std::size_t> out;
  if (rule == DebrisRule::keep) return out;
  const double face_top = at.tip.y + at.face_height;
  const double cap = rule == DebrisRule::side_flow ? at.surface_y + at.side_flow_height : at.surface_y;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (intact[k] > 0) continue;
    const double bottom = p.y[k] - p.radius[k];
    const bool gone = rule == DebrisRule::junk_slot ? (p.x[k] > at.tip.x && bottom > face_top) : bottom > cap;
    if (gone) out.push_back(k);
  }
  return out;
}

}  // namespace drillsim::dem::cutting
