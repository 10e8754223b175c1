#include "cutter_dem/cutting/cut_frame.hpp"

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem::cutting {

const char* frame_name(CutFrameKind k) {
  return k == CutFrameKind::MovingRock ? "moving_rock" : "moving_cutter";
}

CutFrameKind frame_kind(const std::string& name) {
  if (name == "moving_cutter") return CutFrameKind::MovingCutter;
  if (name == "moving_rock") return CutFrameKind::MovingRock;
  throw InputError("loading.frame: '" + name + "' is not a frame (use moving_cutter, moving_rock)");
}

double max_rock_travel(double duration, double v_max, double cut_length, double length) {
  double travel = length;
  if (duration > 0) travel = std::min(travel, duration * v_max);
  if (cut_length > 0) travel = std::min(travel, cut_length);
  return travel;
}

double start_frame(World& w, const CutFrame& f, double v) {
  if (!f.rock_moves()) return 0.0;
  Particles& P = w.particles();
  double kick = 0.0;
  for (std::size_t k = 0; k < P.size(); ++k) {
    const double vx = P.vx[k], vn = vx - v;
    kick += 0.5 * P.mass[k] * (vn * vn - vx * vx);
    P.vx[k] = vn;
  }
  for (std::size_t i : f.rock_walls) w.walls()[i].motion = WallMotion::Velocity;
  drive_rock_walls(w, f, v);
  return kick;
}

void drive_rock_walls(World& w, const CutFrame& f, double v) {
  if (!f.rock_moves()) return;
  for (std::size_t i : f.rock_walls) {
    w.walls()[i].vx = f.rock_vx(v);
    w.walls()[i].vy = 0.0;
  }
}

}  // namespace drillsim::dem::cutting
