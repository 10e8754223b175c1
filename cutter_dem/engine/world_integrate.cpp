// The motion stages: local damping and the central-difference update of the particles (with the
// divergence check), then the walls and rigid bodies.
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "cutter_dem/engine/chunking.hpp"
#include "cutter_dem/engine/local_damping.hpp"
#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem {

void World::stage_integrate() {
  const bool damping = settings_.local_damping != 0.0, track = settings_.track_energy;
  if (damping && track) integrate_kernel<true, true>();
  else if (damping) integrate_kernel<true, false>();
  else if (track) integrate_kernel<false, true>();
  else integrate_kernel<false, false>();
}

template <bool kDamping, bool kTrack>
void World::integrate_kernel() {
  Particles& P = p_;
  const std::size_t n = P.size(), nch = chunk_count(n);
  const double dt = dt_, alpha = settings_.local_damping;
  const double gx = settings_.gravity_x, gy = settings_.gravity_y;
  const double step_limit = settings_.divergence_fraction * r_min_;
  const double limit2 = (step_limit / dt) * (step_limit / dt);
  const double rmax2 = r_max_ * r_max_;
  chunk_a_.assign(nch, 0.0);
  chunk_b_.assign(nch, 0.0);
  chunk_c_.assign(nch, 0.0);
  chunk_d_.assign(nch, 0.0);
  chunk_n_.assign(nch, 0);
  parallel_for(nch, parallel_, [&](std::size_t ch) {
    double damp = 0.0, grav = 0.0, ext = 0.0, max_v2 = 0.0;
    int bad = 0;
    const std::size_t end = std::min(n, (ch + 1) * kChunk);
    for (std::size_t k = ch * kChunk; k < end; ++k) {
      double fx = P.fx[k], fy = P.fy[k], t = P.torque[k];
      double dfx = 0.0, dfy = 0.0, dft = 0.0;
      if constexpr (kDamping) {
        dfx = local_damping_force(fx, P.vx[k], alpha);
        dfy = local_damping_force(fy, P.vy[k], alpha);
        dft = local_damping_force(t, P.omega[k], alpha);
        fx += dfx; fy += dfy; t += dft;
      }
      const double vx = P.vx[k] + fx * P.inv_mass[k] * dt;
      const double vy = P.vy[k] + fy * P.inv_mass[k] * dt;
      const double w = P.omega[k] + t * P.inv_inertia[k] * dt;
      P.vx[k] = vx; P.vy[k] = vy; P.omega[k] = w;
      P.x[k] += vx * dt; P.y[k] += vy * dt; P.theta[k] += w * dt;
      const double v2 = vx * vx + vy * vy;
      max_v2 = std::max(max_v2, v2);
      bad += !(v2 + w * w * rmax2 <= limit2);  // also catches NaN
      if constexpr (kTrack) {
        damp -= (dfx * vx + dfy * vy + dft * w) * dt;
        grav += P.mass[k] * (gx * vx + gy * vy) * dt;
        ext += (P.fext_x[k] * vx + P.fext_y[k] * vy) * dt;
      }
    }
    chunk_a_[ch] = damp; chunk_b_[ch] = grav; chunk_c_[ch] = ext; chunk_d_[ch] = max_v2; chunk_n_[ch] = bad;
  });
  double max_v2 = 0.0;
  long bad = 0;
  for (std::size_t ch = 0; ch < nch; ++ch) {
    max_v2 = std::max(max_v2, chunk_d_[ch]);
    bad += chunk_n_[ch];
  }
  // No particle has moved further than Σ max|v| Δt since the last rebuild: a bound that needs
  // no reference positions (fewer arrays to stream through every step).
  disp_bound_ += std::sqrt(max_v2) * dt;
  if (kTrack) {
    energy_.local_damping += ordered_sum(chunk_a_, nch);
    energy_.gravity_work += ordered_sum(chunk_b_, nch);
    energy_.external_work += ordered_sum(chunk_c_, nch);
  }
  if (bad > 0) {
    for (std::size_t k = 0; k < n; ++k) {
      const double v2 = P.vx[k] * P.vx[k] + P.vy[k] * P.vy[k] + P.omega[k] * P.omega[k] * rmax2;
      if (v2 <= limit2) continue;
      throw SimulationError(fmt::format(
          "the simulation diverged at step {}, t = {:.6g} s: particle {} moves {:.3g} m in one step "
          "(speed {:.3g} m/s, more than {} of the smallest radius). Likely cause: the timestep {:.3g} s is too "
          "large for the stiffness (critical {:.3g} s), particles were made overlapping, or a wall or body "
          "moves too fast",
          steps_, time_, P.id[k], std::sqrt(v2) * dt, std::sqrt(v2), settings_.divergence_fraction, dt,
          dt_critical_));
    }
  }
}

void World::stage_walls() {
  const double dt = dt_;
  for (Wall& w : walls_) {
    if (w.motion != WallMotion::Servo) continue;
    const double len = w.loaded_length > 0 ? w.loaded_length : std::hypot(w.bx - w.ax, w.by - w.ay);
    const double stress = -(w.force_x * w.dir_x + w.force_y * w.dir_y) / len;  // compression positive
    const double k = std::max(w.stiffness_in_contact, w.model.kn + w.model.modulus);
    double v = w.servo_relaxation * len * (w.servo_stress - stress) / (k * dt);
    v = std::clamp(v, -w.servo_max_speed, w.servo_max_speed);
    w.vx = v * w.dir_x;
    w.vy = v * w.dir_y;
  }
  for (RigidBody& b : bodies_) {
    const double gx = b.gravity ? settings_.gravity_x * b.mass : 0.0;
    const double gy = b.gravity ? settings_.gravity_y * b.mass : 0.0;
    if (b.dynamic_x) b.vx += (b.force_x + b.applied_fx + gx) / b.mass * dt;
    if (b.dynamic_y) b.vy += (b.force_y + b.applied_fy + gy) / b.mass * dt;
    b.x += b.vx * dt;
    b.y += b.vy * dt;
  }
  for (Wall& w : walls_) {
    if (w.motion == WallMotion::Body) {
      w.vx = bodies_[w.body].vx;
      w.vy = bodies_[w.body].vy;
    }
    if (w.motion == WallMotion::Fixed) continue;
    w.ax += w.vx * dt; w.bx += w.vx * dt;
    w.ay += w.vy * dt; w.by += w.vy * dt;
  }
}

}  // namespace drillsim::dem
