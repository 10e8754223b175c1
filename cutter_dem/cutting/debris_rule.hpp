#pragma once
// What happens to the cut rock that has come loose (issue #12 item 8). In 2D the chips cannot flow
// sideways past the cutter as they do in a groove: they stay in the section, pile against the face
// and are run over again. A debris rule removes some of them, as the mud and the groove's sides do:
//
//   keep           nothing is removed (the default: the section's own debris).
//   junk_slot      loose grains ahead of the tip lying wholly above the face's top (tip + height),
//                  as chips that slide up a PDC face are flushed into the junk slot.
//   above_surface  loose grains lying wholly above the original surface (the mean reference surface,
//                  where the lowered cutter first touched the intact rock), anywhere along the cut: the
//                  cut rock once it has been lifted out of the groove (the thesis model removed its
//                  debris every cycle).
//   side_flow      loose grains lying wholly above a cap height h_s over the original surface, anywhere
//                  along the cut. In 3D the heap a cutter pushes spills sideways past the cutter's edges
//                  and stops growing; a heap of cuttings at their angle of repose φ_c standing across a
//                  cutter of width D rises at most h_s = (D/2)·tan φ_c above the surface (the ridge's
//                  cross-section, a triangle on the cutter's width). The 2D section keeps the heap up to
//                  that height and loses what would have spilled: a pile whose size does not grow with the
//                  length of the cut, between `keep` (grows without bound in 2D) and `above_surface`
//                  (none). A stated rule (decision 115), not a 3D result: D and φ_c are its inputs.
//
// "Loose" is a grain with no intact bond left (intact_bonds_per_particle). A removed grain takes its
// kinetic energy with it (booked as removed energy; the account closes). Applied every
// `debris_interval_steps` steps.
#include <string>
#include <vector>

#include "cutter_dem/cutting/cutter_geometry.hpp"
#include "cutter_dem/engine/particles.hpp"

namespace drillsim::dem::cutting {

enum class DebrisRule { keep, junk_slot, above_surface, side_flow };
const char* debris_rule_name(DebrisRule r);
/// Parses "keep", "junk_slot", "above_surface", "side_flow"; throws std::invalid_argument otherwise.
DebrisRule debris_rule_from(const std::string& name);

inline constexpr long debris_interval_steps = 1000;

/// Where the rule looks: the tip, the face's height, the original surface and side_flow's cap above it (m).
struct DebrisFrame {
  Point tip;
  double face_height = 0.0;
  double surface_y = 0.0;
  double side_flow_height = 0.0;
};

/// side_flow's inputs: the cutter's width across the groove in 3D and the cuttings' angle of repose.
struct SideFlow {
  double cutter_width = 0.013;       // D, m (a 13 mm cutter)
  double repose_angle = 35.0 * 3.14159265358979323846 / 180.0;  // φ_c, rad (35°; crushed rock 35–40°)
  /// h_s = (D/2)·tan φ_c, m: the highest a heap of cuttings stands across the cutter's width.
  double cap_height() const;
};

/// The storage indices of the grains the rule removes now (`intact[k]`: intact bonds of grain k).
std::vector<std::size_t> debris_to_remove(DebrisRule rule, const Particles& p, const std::vector<int>& intact,
                                          const DebrisFrame& at);

}  // namespace drillsim::dem::cutting
