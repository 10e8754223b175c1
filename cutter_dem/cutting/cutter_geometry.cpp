#include "cutter_dem/cutting/cutter_geometry.hpp"

#include <algorithm>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem::cutting {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::string CutterGeometry::check() const {
  if (!(back_rake > -kPi / 3 && back_rake < kPi / 3)) return "back_rake must be between -60 and 60 deg";
  if (!(cutter_angle > kPi / 6 && cutter_angle < 5 * kPi / 6)) return "cutter_angle must be between 30 and 150 deg";
  // The flank must rise behind the tip (a positive clearance), or the cutter would plough with its side.
  const double flank_angle = kPi / 2 - back_rake + cutter_angle;  // from +x
  if (!(std::sin(flank_angle) > 0.0 && std::cos(flank_angle) < 0.0))
    return fmt::format("back_rake and cutter_angle leave no clearance behind the tip (the flank would run at {:.1f} "
                       "deg from the cutting direction); use cutter_angle < 90 deg + back_rake",
                       flank_angle * 180 / kPi);
  if (!(height > 0)) return "height must be > 0";
  if (!(length > 0)) return "length must be > 0";
  if (!(blade_height >= 0)) return "blade_height must be >= 0";
  if (!(contact_modulus > 0)) return "contact_modulus must be > 0";
  if (!(stiffness_ratio > 0)) return "stiffness_ratio must be > 0";
  if (!(friction >= 0)) return "friction must be >= 0";
  if (!(mass > 0)) return "mass must be > 0";
  return {};
}

std::array<Point, 4> cutter_outline(const CutterGeometry& g, Point tip) {
  const double face_len = outline_height(g) / std::cos(g.back_rake);
  const Point f{std::sin(g.back_rake), std::cos(g.back_rake)};
  const double flank_angle = kPi / 2 - g.back_rake + g.cutter_angle;
  const Point b{std::cos(flank_angle), std::sin(flank_angle)};
  const Point a{tip.x + face_len * f.x, tip.y + face_len * f.y};
  const Point back{tip.x + g.length * b.x, tip.y + g.length * b.y};
  const Point top{back.x + face_len * f.x, back.y + face_len * f.y};
  // Counter-clockwise (the rock lies ahead of and below the face, x forward, y up).
  return {tip, a, top, back};
}

double outline_height(const CutterGeometry& g) { return std::max(g.height, g.blade_height); }

double cutter_front_reach(const CutterGeometry& g) {
  return std::max(0.0, outline_height(g) * std::tan(g.back_rake));
}

bool disk_overlaps_cutter(const CutterGeometry& g, Point tip, double cx, double cy, double r) {
  const auto v = cutter_outline(g, tip);  // convex, counter-clockwise
  bool inside = true;
  double nearest2 = 1e300;
  for (int e = 0; e < 4; ++e) {
    const Point a = v[e], b = v[(e + 1) % 4];
    const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
    if (ex * (cy - a.y) - ey * (cx - a.x) < 0) inside = false;
    const double s = len2 > 0 ? std::clamp(((cx - a.x) * ex + (cy - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
    const double dx = a.x + s * ex - cx, dy = a.y + s * ey - cy;
    nearest2 = std::min(nearest2, dx * dx + dy * dy);
  }
  return inside || nearest2 < r * r;
}

CutterHandle add_cutter(World& world, const CutterGeometry& g, Point tip) {
  CutterHandle h;
  h.tip0 = tip;
  RigidBody body;
  body.mass = g.mass;
  body.dynamic_y = true;
  h.body = world.add_body(body);
  const auto v = cutter_outline(g, tip);
  for (int e = 0; e < 4; ++e) {
    Wall w;
    w.ax = v[e].x; w.ay = v[e].y;
    w.bx = v[(e + 1) % 4].x; w.by = v[(e + 1) % 4].y;
    w.model.modulus = g.contact_modulus;
    w.model.stiffness_ratio = g.stiffness_ratio;
    w.model.friction = g.friction;
    w.motion = WallMotion::Body;
    w.body = static_cast<int>(h.body);
    h.walls[e] = world.add_wall(w);
  }
  // The corners join the edges, so that a grain at a corner (the tip) is one contact, not two.
  for (int e = 0; e < 4; ++e) {
    Wall& w = world.walls()[h.walls[e]];
    w.joined_at_a = static_cast<int>(h.walls[(e + 3) % 4]);
    w.joined_at_b = static_cast<int>(h.walls[(e + 1) % 4]);
  }
  return h;
}

Point cutter_tip(const World& world, const CutterHandle& h) {
  const Wall& w = const_cast<World&>(world).walls()[h.walls[0]];
  return {w.ax, w.ay};
}

void set_cutter_horizontal_velocity(World& world, const CutterHandle& h, double vx) {
  world.bodies()[h.body].vx = vx;
  for (auto w : h.walls) world.walls()[w].vx = vx;
}

}  // namespace drillsim::dem::cutting
