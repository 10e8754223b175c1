#pragma once
// The frame a cut is run in (`loading.frame`), for the Galilean test (docs/cutting.md, "The
// Galilean test"):
//   moving_cutter (default)  the rock is held by fixed walls, the cutter moves at V(t);
//   moving_rock              the cutter's horizontal position is held (its vertical motion is
//                            dynamic as always), the specimen and its walls (left, right, bottom)
//                            move at −V(t).
// Contacts, bonds and the cutter see only relative motion, so the two frames must give the same cut;
// local damping −α|F| sign(v) acts on absolute velocities and may not: that is what the test checks.
//
// In moving_rock every particle gets −V added once, when the cut starts; afterwards only the walls
// are kept at −V(t). While V(t) changes the particles are then driven by the walls and contacts:
// that is the rock frame's physics only for a constant V (only then is the frame inertial). Use a
// constant speed in this frame.
//
// Positions in the rock's coordinates (where the rock was when the cut began) are x − rock_shift,
// rock_shift = ∫ −V dt the rock's displacement: the depth's reference surface, the end-of-specimen
// check and the fluid box are fixed to the rock and read through them.
#include <array>
#include <cstddef>
#include <string>

namespace drillsim::dem {
class World;
}

namespace drillsim::dem::cutting {

enum class CutFrameKind { MovingCutter, MovingRock };

/// "moving_cutter" or "moving_rock" (the YAML value of loading.frame).
const char* frame_name(CutFrameKind k);
/// The kind named `name`; throws InputError naming loading.frame for anything else.
CutFrameKind frame_kind(const std::string& name);

struct CutFrame {
  CutFrameKind kind = CutFrameKind::MovingCutter;
  std::array<std::size_t, 3> rock_walls{};  // the specimen's walls (bottom, left, right) in the world
  double rock_shift = 0.0;                  // the rock's displacement since the cut began, ∫ −V dt, m

  bool rock_moves() const { return kind == CutFrameKind::MovingRock; }
  /// The cutter's horizontal velocity for the relative speed v (m/s): v, or 0 when the rock moves.
  double cutter_vx(double v) const { return rock_moves() ? 0.0 : v; }
  /// The rock's horizontal velocity for the relative speed v (m/s): 0, or −v when the rock moves.
  double rock_vx(double v) const { return rock_moves() ? -v : 0.0; }
  /// A horizontal position x of the frame in the rock's coordinates: x − rock_shift, m.
  double in_rock(double x) const { return x - rock_shift; }
  /// The rock moved at rock_vx(v) for dt (s): rock_shift += rock_vx(v) · dt.
  void advance(double v, double dt) { rock_shift += rock_vx(v) * dt; }
};

/// How far the rock may travel in a run that stops after `duration` s (0: no limit) at speeds up to
/// `v_max` m/s, or after `cut_length` m (0: no limit), in a specimen `length` m long (the cutter
/// stops at its end anyway), m: min(duration · v_max, cut_length, length) over the limits given.
double max_rock_travel(double duration, double v_max, double cut_length, double length);

/// The cut starts in the frame: when the rock moves, every particle's velocity gets −v added and the
/// rock's walls move at −v (WallMotion::Velocity). Returns the kinetic energy this gave the
/// particles, J/m: ΔE_k = Σ ½ m ((v_x − v)² − v_x²) (0 when the cutter moves).
double start_frame(World& w, const CutFrame& f, double v);

/// Keeps the rock's walls at rock_vx(v) (nothing when the cutter moves).
void drive_rock_walls(World& w, const CutFrame& f, double v);

}  // namespace drillsim::dem::cutting
