#include "cutter_dem/debris/repose_pile.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "cutter_dem/engine/restitution.hpp"
#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem {

namespace {

/// Slope (rad, positive) of the line fitted to the surface heights h(x) of one flank, over the
/// part between 15 % and 85 % of the pile's height (the rounded top and the toe left out).
double flank_angle(const std::vector<double>& xs, const std::vector<double>& hs, double height) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    if (hs[k] < 0.15 * height || hs[k] > 0.85 * height) continue;
    sx += xs[k]; sy += hs[k]; sxx += xs[k] * xs[k]; sxy += xs[k] * hs[k];
    ++n;
  }
  if (n < 3) return 0.0;
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return std::atan(std::fabs(slope));
}

}  // namespace

ReposeResult repose_pile(const Material& m, const ReposeSettings& s) {
  const double r_min = m.radius_min, r_max = m.radius_min * m.radius_ratio;
  const double spacing = 2.0 * r_max, column_width = s.columns * spacing;
  const double rho = m.bulk_density / (1.0 - 0.16);  // grain density of the packed rock (design)
  WorldSettings ws;
  ws.gravity_y = -s.gravity;
  ws.timestep_safety = 0.5;
  World w(ws);
  ContactModel c;
  c.modulus = s.contact_modulus;
  c.stiffness_ratio = m.contact_stiffness_ratio;
  c.friction = m.friction;
  c.rolling_friction = m.rolling_friction;
  c.normal_damping_ratio = damping_ratio_for_restitution(s.restitution);
  w.set_contact_model(c);
  Random rng(Random::derive(s.seed, 0x9113));
  const double x0 = 0.0;
  for (int row = 0; row < s.rows; ++row)
    for (int col = 0; col < s.columns; ++col) {
      const double x = x0 + (col + 0.5) * spacing + rng.uniform(-0.05, 0.05) * r_min;
      const double y = (row + 0.5) * spacing;
      w.add_particle(x, y, rng.uniform(r_min, r_max), rho);
    }
  // The floor, rough as broken rock (the grains' own friction and rolling friction), wide enough
  // for the pile; the column's side walls, removed at the release.
  const double floor_half = 6.0 * column_width;
  Wall floor;
  floor.model = c;
  floor.ax = x0 + 0.5 * column_width - floor_half; floor.ay = 0.0;
  floor.bx = x0 + 0.5 * column_width + floor_half; floor.by = 0.0;
  w.add_wall(floor);
  Wall side = floor;
  side.model.friction = 0.0;
  side.model.rolling_friction = 0.0;
  side.ax = side.bx = x0; side.ay = 0.0; side.by = (s.rows + 2) * spacing;
  const std::size_t left = w.add_wall(side);
  side.ax = side.bx = x0 + column_width;
  const std::size_t right = w.add_wall(side);
  // Settle in the column, then release: the side walls go far away.
  w.prepare();
  const double settle_column = 0.3;
  while (w.time() < settle_column) w.step();
  (void)left;
  Wall& dam = w.walls()[right];
  if (s.dam_speed > 0.0) {  // drawn back slowly: the grains slump quasi-statically behind it
    dam.motion = WallMotion::Velocity;
    dam.vx = s.dam_speed;
  } else {
    dam.ax = dam.bx = dam.ax + 1.0;  // removed at once (1 m away: no longer touched)
  }
  w.request_rebuild();
  const double t_release = w.time();
  while (w.time() - t_release < s.settle_time) w.step();

  // The surface: the highest grain top in bins of one R_max along x.
  const Particles& P = w.particles();
  double xmin = 1e9, xmax = -1e9, top = 0;
  for (std::size_t k = 0; k < P.size(); ++k) {
    if (P.y[k] < 0 || P.y[k] > 1.0) continue;  // none expected: grains stay on the floor
    xmin = std::min(xmin, P.x[k]); xmax = std::max(xmax, P.x[k]);
    top = std::max(top, P.y[k] + P.radius[k]);
  }
  const int nbin = std::max(4, static_cast<int>((xmax - xmin) / r_max));
  std::vector<double> hx(static_cast<std::size_t>(nbin)), hy(static_cast<std::size_t>(nbin), 0.0);
  for (int b = 0; b < nbin; ++b) hx[static_cast<std::size_t>(b)] = xmin + (b + 0.5) * (xmax - xmin) / nbin;
  for (std::size_t k = 0; k < P.size(); ++k) {
    const int b = std::clamp(static_cast<int>((P.x[k] - xmin) / (xmax - xmin) * nbin), 0, nbin - 1);
    hy[static_cast<std::size_t>(b)] = std::max(hy[static_cast<std::size_t>(b)], P.y[k] + P.radius[k]);
  }
  ReposeResult r;
  r.angle_rad = flank_angle(hx, hy, top);
  r.height_m = top;
  r.width_m = xmax - xmin;
  r.kinetic_energy_J_per_m = w.energy().kinetic;
  r.grains = static_cast<int>(P.size());
  return r;
}

}  // namespace drillsim::dem
