#include "cutter_dem/ucs/ucs_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "cutter_dem/genesis/bond_specimen.hpp"

namespace drillsim::dem {

namespace {

struct Extent { double x0, x1, y0, y1; };
Extent extent_of(const Particles& P) {
  Extent e{1e300, -1e300, 1e300, -1e300};
  for (std::size_t k = 0; k < P.size(); ++k) {
    e.x0 = std::min(e.x0, P.x[k] - P.radius[k]); e.x1 = std::max(e.x1, P.x[k] + P.radius[k]);
    e.y0 = std::min(e.y0, P.y[k] - P.radius[k]); e.y1 = std::max(e.y1, P.y[k] + P.radius[k]);
  }
  return e;
}

long count_mode(const std::vector<BrokenBond>& c, BondFailure m) {
  return std::count_if(c.begin(), c.end(), [m](const BrokenBond& b) { return b.mode == m; });
}

}  // namespace

UcsResult run_ucs_test(const Specimen& specimen, const Material& material, const UcsSettings& s,
                       const std::function<void(double, const std::string&)>& progress) {
  s.validate();
  WorldSettings ws;
  s.numerics.apply(ws);
  ws.min_parallel_particles = s.min_parallel_particles;
  World w = make_bonded_world(specimen, material, ws);
  {  // dashpots (damping: dashpots) on the grains' contacts and, below, the platens'
    ContactModel grains = w.contact_model();
    s.numerics.apply(grains);
    w.set_contact_model(grains);
  }
  UcsResult res;
  res.bonds = w.bond_count();

  // Release: the box is gone; the locked-in stress relaxes into the new bonds.
  w.run(s.release_steps);
  w.prepare();
  const Extent e = extent_of(w.particles());
  const double width0 = e.x1 - e.x0, height0 = e.y1 - e.y0, r_max = specimen.radius.empty() ? 0 :
      *std::max_element(specimen.radius.begin(), specimen.radius.end());
  res.width0 = width0;
  res.height0 = height0;

  // Platens (and side walls for the biaxial test), wider than the specimen.
  Wall platen;
  platen.model.kn = s.platen_stiffness_factor * material.contact_modulus;  // k_n = factor·E_c·t
  platen.model.stiffness_ratio = material.contact_stiffness_ratio;
  platen.model.friction = s.platen_friction;
  s.numerics.apply(platen.model);
  const double over = 0.5 * width0;
  const bool biaxial = s.confining_stress > 0.0;
  platen.motion = biaxial ? WallMotion::Servo : WallMotion::Velocity;
  platen.servo_stress = s.confining_stress;
  platen.loaded_length = width0;
  platen.servo_max_speed = s.platen_speed;
  platen.ax = e.x0 - over; platen.ay = e.y0; platen.bx = e.x1 + over; platen.by = e.y0;
  platen.dir_x = 0; platen.dir_y = 1;
  platen.vy = biaxial ? 0.0 : s.platen_speed;
  const std::size_t bottom = w.add_wall(platen);
  platen.ay = platen.by = e.y1;
  platen.dir_y = -1;
  platen.vy = biaxial ? 0.0 : -s.platen_speed;
  const std::size_t top = w.add_wall(platen);
  std::size_t left = 0, right = 0;
  if (biaxial) {
    Wall side = platen;
    side.motion = WallMotion::Servo;
    side.servo_stress = s.confining_stress;
    side.loaded_length = height0;
    // The specimen dilates quickly as it fails (here up to ~10× the platen speed): slower side
    // walls would let the confinement climb far above σ3 after the peak.
    side.servo_max_speed = 20.0 * s.platen_speed;
    side.vx = side.vy = 0.0;
    side.ax = side.bx = e.x0; side.ay = e.y0 - 0.5 * over; side.by = e.y1 + 0.5 * over;
    side.dir_x = 1; side.dir_y = 0;
    left = w.add_wall(side);
    side.ax = side.bx = e.x1;
    side.dir_x = -1;
    right = w.add_wall(side);
  }

  // Lateral gauges (UCS): the grains on each side within one largest diameter of the edge, in the
  // middle 60% of the height (away from the platens).
  std::vector<ParticleId> gauge_left, gauge_right;
  {
    const Particles& P = w.particles();
    for (std::size_t k = 0; k < P.size(); ++k) {
      if (P.y[k] < e.y0 + 0.2 * height0 || P.y[k] > e.y1 - 0.2 * height0) continue;
      if (P.x[k] - P.radius[k] < e.x0 + 2 * r_max) gauge_left.push_back(P.id[k]);
      if (P.x[k] + P.radius[k] > e.x1 - 2 * r_max) gauge_right.push_back(P.id[k]);
    }
  }
  auto gauge_width = [&]() {
    const Particles& P = w.particles();
    double l = 0, r = 0;
    for (ParticleId id : gauge_left) l += P.x[w.index_of(id)];
    for (ParticleId id : gauge_right) r += P.x[w.index_of(id)];
    return r / static_cast<double>(gauge_right.size()) - l / static_cast<double>(gauge_left.size());
  };

  // Biaxial: confine first (all four walls servo to σ3), then load axially.
  if (biaxial) {
    for (int it = 0; it < 200; ++it) {
      w.run(100);
      const auto& W = w.walls();
      const double gap = W[top].ay - W[bottom].ay;
      w.walls()[left].loaded_length = w.walls()[right].loaded_length = gap;
      const double sy = 0.5 * (std::fabs(W[top].force_y) + std::fabs(W[bottom].force_y)) / width0;
      const double sx = 0.5 * (std::fabs(W[left].force_x) + std::fabs(W[right].force_x)) / gap;
      if (std::fabs(sy - s.confining_stress) < 0.02 * s.confining_stress &&
          std::fabs(sx - s.confining_stress) < 0.02 * s.confining_stress)
        break;
    }
    for (std::size_t wi : {bottom, top}) {
      Wall& p = w.walls()[wi];
      p.motion = WallMotion::Velocity;
      p.vx = 0;
      p.vy = p.dir_y * s.platen_speed;
    }
  }

  const double gap0 = w.walls()[top].ay - w.walls()[bottom].ay;
  const double lat0 = biaxial ? w.walls()[right].ax - w.walls()[left].ax : gauge_width();
  res.start = ParticleSnapshot::of(w);
  res.particles = w.particles().size();
  const long steps0 = w.step_count();
  const auto t0 = std::chrono::steady_clock::now();
  double peak = 0.0;
  long since_progress = 0;
  for (;;) {
    w.run(s.record_every);
    const auto& W = w.walls();
    const double gap = W[top].ay - W[bottom].ay;
    const double ea = (gap0 - gap) / gap0;
    const double sa = 0.5 * (std::fabs(W[top].force_y) + std::fabs(W[bottom].force_y)) / width0;
    double el, sl = 0.0;
    if (biaxial) {
      w.walls()[left].loaded_length = w.walls()[right].loaded_length = gap;
      el = (W[right].ax - W[left].ax - lat0) / lat0;
      sl = 0.5 * (std::fabs(W[left].force_x) + std::fabs(W[right].force_x)) / gap;
    } else {
      el = (gauge_width() - lat0) / lat0;
    }
    UcsCurve& c = res.curve;
    c.time.push_back(w.time());
    c.axial_strain.push_back(ea);
    c.lateral_strain.push_back(el);
    c.axial_stress.push_back(sa);
    c.lateral_stress.push_back(sl);
    c.cracks_tensile.push_back(count_mode(w.broken_bonds(), BondFailure::Tensile));
    c.cracks_shear.push_back(count_mode(w.broken_bonds(), BondFailure::Shear));
    if (sa > peak) {
      peak = sa;
      if (c.time.size() % 4 == 0 || sa > 0.9 * peak) res.peak = ParticleSnapshot::of(w);
    }
    if (progress && ++since_progress >= 20) {
      since_progress = 0;
      progress(std::min(1.0, ea / s.max_axial_strain),
               fmt::format("strain {:.2e}, stress {:.1f} MPa, cracks {}", ea, sa / 1e6, w.broken_bonds().size()));
    }
    // After the peak, once bonds have broken (as the load frame's rule): before the first crack a
    // fall is the specimen settling from its genesis stress (seen with slits, bond_interface.hpp).
    if (peak > 0 && sa < s.post_peak_fraction * peak && sa < peak - 0.2 * (peak - s.confining_stress) &&
        !w.broken_bonds().empty()) {
      res.stop_reason = fmt::format("stress fell below {} of the peak", s.post_peak_fraction);
      break;
    }
    if (ea > s.max_axial_strain) {
      res.stop_reason = fmt::format("axial strain reached {}", s.max_axial_strain);
      break;
    }
  }
  res.loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.steps = w.step_count() - steps0;
  res.particle_steps_per_second =
      static_cast<double>(res.particles) * static_cast<double>(res.steps) / std::max(res.loop_seconds, 1e-9);
  res.timestep = w.timestep();
  res.critical_timestep = w.critical_timestep();
  res.cracks = w.broken_bonds();
  res.end = ParticleSnapshot::of(w);
  // E and ν from the deviator (σ_a − σ_3) so that a biaxial test reads the same modulus.
  UcsCurve dev = res.curve;
  for (double& v : dev.axial_stress) v -= s.confining_stress;
  res.figures = analyse_ucs_curve(dev);
  res.figures.ucs += s.confining_stress;
  res.residual = residual_strength(res.curve, res.figures);
  return res;
}

}  // namespace drillsim::dem
