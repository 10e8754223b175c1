#include "cutter_dem/engine/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/error.hpp"
#include "core/hash.hpp"
#include "cutter_dem/engine/contact_law.hpp"
#include "cutter_dem/engine/rolling_resistance.hpp"
#include "cutter_dem/engine/segment_contact.hpp"

namespace drillsim::dem {

World::World(WorldSettings settings) : settings_(settings) {}

ParticleId World::add_particle(double x, double y, double radius, double density) {
  const ParticleId id = next_id_++;
  p_.add(id, x, y, radius, density);
  index_of_id_.push_back(static_cast<std::int64_t>(p_.size() - 1));
  rebuild_requested_ = true;
  return id;
}

std::size_t World::add_wall(const Wall& w) {
  walls_.push_back(w);
  rebuild_requested_ = true;
  return walls_.size() - 1;
}

std::size_t World::add_body(const RigidBody& b) {
  bodies_.push_back(b);
  return bodies_.size() - 1;
}

void World::add_bond(ParticleId a, ParticleId b, const BondProperties& props) {
  if (index_of(a) < 0 || index_of(b) < 0) throw SimulationError("add_bond: particle was removed");
  bid_a_.push_back(a);
  bid_b_.push_back(b);
  bi_.push_back(static_cast<std::uint32_t>(index_of(a)));
  bj_.push_back(static_cast<std::uint32_t>(index_of(b)));
  bprops_.push_back(props);
  bforces_.push_back({});
  bstate_.push_back(BondState::Intact);
  bshear_.push_back(0.0);  // the pair's contact state moves here from the Verlet list at the rebuild
  broll_.push_back(0.0);
  bcoef_.push_back({});
  coefficients_stale_ = true;
  rebuild_requested_ = true;
}

void World::reserve_bonds(std::size_t n) {
  bid_a_.reserve(n); bid_b_.reserve(n); bi_.reserve(n); bj_.reserve(n); bprops_.reserve(n); bforces_.reserve(n);
  bstate_.reserve(n); bshear_.reserve(n); broll_.reserve(n); bcoef_.reserve(n);
}

void World::remove_particle(ParticleId id) {
  pending_removal_.push_back(id);
  rebuild_requested_ = true;
}

std::int64_t World::index_of(ParticleId id) const {
  return id < index_of_id_.size() ? index_of_id_[id] : -1;
}

void World::prepare() {
  if (!prepared_ || needs_rebuild()) rebuild();
  prepared_ = true;
}

void World::step() {
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  auto lap = [&](int stage) {
    const auto t1 = clock::now();
    times_.seconds[stage] += std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  };
  if (!prepared_ || needs_rebuild()) rebuild();
  prepared_ = true;
  if (coefficients_stale_) compute_pair_coefficients();
  if (!initial_energy_set_) {
    energy_.initial_stored = energy().stored();
    initial_energy_set_ = true;
  }
  lap(0);
  // One parallel region per step, one barrier inside it: the force phase writes each particle's
  // in-block sums and the per-pair arrays, the motion phase reads them. Below
  // min_parallel_particles (or with one thread) no OpenMP call is made at all: a region costs
  // microseconds, far more on an oversubscribed machine, which dominates small worlds.
  bool threaded = false;
#ifdef _OPENMP
  threaded = parallel_ && omp_get_max_threads() > 1;
#endif
  if (threaded) {
#ifdef _OPENMP
    if (pending_cracks_.size() < static_cast<std::size_t>(omp_get_max_threads()))
      pending_cracks_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    if (times_.thread_busy.size() < static_cast<std::size_t>(omp_get_max_threads()))
      times_.thread_busy.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
    {
      const Team team{omp_get_thread_num(), omp_get_num_threads()};
      const auto f0 = clock::now();
      force_phase(team);
      const auto f1 = clock::now();
#pragma omp barrier
#pragma omp master
      lap(1);
      const auto m0 = clock::now();
      motion_phase(team);
      const auto m1 = clock::now();
      auto& busy = times_.thread_busy[static_cast<std::size_t>(team.id)];  // this thread's own element
      busy[0] += std::chrono::duration<double>(f1 - f0).count();
      busy[1] += std::chrono::duration<double>(m1 - m0).count();
    }
#endif
  } else {
    force_phase(Team{});
    lap(1);
    motion_phase(Team{});
  }
  lap(2);
  finish_step();
  time_ += dt_;
  ++steps_;
  lap(3);
#ifdef DRILLSIM_HEAVY_VALIDATION
  check_invariants();
#endif
}

std::size_t World::bond_count() const {
  std::size_t n = 0;
  for (BondState s : bstate_) n += s == BondState::Intact;
  return n;
}

std::size_t World::interface_count() const {
  std::size_t n = 0;
  for (BondState s : bstate_) n += s == BondState::Interface;
  return n;
}

std::vector<World::BondView> World::bonds() const {
  std::vector<BondView> out;
  out.reserve(bond_count());  // at its size (grown by doubling it was a cut's memory peak: issue 17 item 4)
  for_each_intact_bond([&](ParticleId a, ParticleId b, const BondForces& f, const BondProperties& p) {
    out.push_back({a, b, f, p});
  });
  return out;
}

namespace {
bool touching(const Particles& p, std::uint32_t i, std::uint32_t j, double skin = 0.0) {
  const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], rs = p.radius[i] + p.radius[j] + skin;
  return dx * dx + dy * dy < rs * rs;
}
}  // namespace

std::vector<PairKey> World::verlet_pair_keys() const {
  std::vector<PairKey> keys(pkey_);
  for (std::size_t b = 0; b < bi_.size(); ++b)
    if (bstate_[b] == BondState::Intact && touching(p_, bi_[b], bj_[b], skin_)) keys.push_back(pair_key(bid_a_[b], bid_b_[b]));
  return keys;
}

std::size_t World::verlet_pair_count() const {
  std::size_t n = pi_.size();
  for (std::size_t b = 0; b < bi_.size(); ++b) n += bstate_[b] == BondState::Intact && touching(p_, bi_[b], bj_[b], skin_);
  return n;
}

std::size_t World::contact_count() const {
  std::size_t n = 0;
  for (std::size_t q = 0; q < pi_.size(); ++q) n += touching(p_, pi_[q], pj_[q]);
  for (std::size_t b = 0; b < bi_.size(); ++b) n += touching(p_, bi_[b], bj_[b]);  // bonded (or just broken) pairs
  return n;
}

std::vector<World::ContactView> World::contacts() const {
  std::vector<ContactView> out;
  out.reserve(contact_count());
  for_each_contact([&](const ContactView& c) { out.push_back(c); });
  return out;
}

void World::for_each_contact(const std::function<void(const ContactView&)>& f) const {
  auto add = [&](std::uint32_t i, std::uint32_t j, double shear, double cn, bool bonded) {
    const double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i], d = std::sqrt(dx * dx + dy * dy);
    const double overlap = p_.radius[i] + p_.radius[j] - d;
    if (overlap <= 0.0) return;
    double vn = 0.0;
    if (d > 0.0) vn = ((p_.vx[j] - p_.vx[i]) * dx + (p_.vy[j] - p_.vy[i]) * dy) / d;
    const double kn = pair_normal_stiffness(contact_, p_.radius[i], p_.radius[j]);
    f({p_.id[i], p_.id[j], std::max(0.0, kn * overlap - cn * vn), shear, bonded});
  };
  for (std::size_t q = 0; q < pi_.size(); ++q)
    add(pi_[q], pj_[q], pshear_[q], q < pcoef_.size() ? pcoef_[q].cn : 0.0, false);
  for (std::size_t b = 0; b < bi_.size(); ++b)
    add(bi_[b], bj_[b], bshear_[b], b < bcoef_.size() ? bcoef_[b].cn : 0.0, bstate_[b] == BondState::Intact);
}

void World::check_invariants() const {
  const Particles& P = p_;
  const std::size_t n = P.size();
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(P.x[k]) || !std::isfinite(P.y[k]) || !std::isfinite(P.vx[k]) || !std::isfinite(P.vy[k]) ||
        !std::isfinite(P.omega[k]))
      throw SimulationError(fmt::format("invariant violated at step {}, t = {:.6g} s: particle {} has a non-finite "
                                        "position, velocity or spin (x {}, y {}, vx {}, vy {}, omega {})",
                                        steps_, time_, P.id[k], P.x[k], P.y[k], P.vx[k], P.vy[k], P.omega[k]));
  for (std::size_t b = 0; b < bstate_.size(); ++b) {
    if (bstate_[b] != BondState::Intact) continue;
    const std::int64_t ia = index_of(bid_a_[b]), ib = index_of(bid_b_[b]);
    const bool ok = ia >= 0 && ib >= 0 && static_cast<std::size_t>(ia) < n && static_cast<std::size_t>(ib) < n &&
                    bi_[b] == static_cast<std::uint32_t>(ia) && bj_[b] == static_cast<std::uint32_t>(ib) &&
                    P.id[bi_[b]] == bid_a_[b] && P.id[bj_[b]] == bid_b_[b];
    if (!ok)
      throw SimulationError(fmt::format("invariant violated at step {}, t = {:.6g} s: intact bond {} between particles "
                                        "{} and {} refers to a particle that is gone or to the wrong storage slot",
                                        steps_, time_, b, bid_a_[b], bid_b_[b]));
  }
  if (steps_ == 0) return;  // no step's forces yet
  // Σ F_k − Σ (m_k g + F_ext,k) − Σ (wall contact forces on particles) = Σ internal pair forces = 0.
  // The walls' force_x/y are the particles' force ON the wall, so the wall term is added back.
  double sx = 0.0, sy = 0.0, scale = 0.0;
  const double gx = settings_.gravity_x, gy = settings_.gravity_y;
  for (std::size_t k = 0; k < n; ++k) {
    const double ex = P.mass[k] * gx + P.fext_x[k], ey = P.mass[k] * gy + P.fext_y[k];
    sx += P.fx[k] - ex;
    sy += P.fy[k] - ey;
    scale += std::fabs(P.fx[k]) + std::fabs(P.fy[k]) + std::fabs(ex) + std::fabs(ey);
  }
  for (const Wall& w : walls_) {
    sx += w.force_x;
    sy += w.force_y;
    scale += std::fabs(w.force_x) + std::fabs(w.force_y);
  }
  const double residual = std::hypot(sx, sy);
  if (!(residual <= 1e-9 * scale + 1e-300))
    throw SimulationError(fmt::format("invariant violated at step {}, t = {:.6g} s: the internal forces do not cancel "
                                      "(Newton's third law): their sum is ({:.6g}, {:.6g}) N/m against a total force "
                                      "magnitude of {:.6g} N/m",
                                      steps_, time_, sx, sy, scale));
}

std::vector<int> World::coordination() const {
  std::vector<int> c(p_.size(), 0);
  for (std::size_t q = 0; q < pi_.size(); ++q)
    if (touching(p_, pi_[q], pj_[q])) { ++c[pi_[q]]; ++c[pj_[q]]; }
  // A bonded pair counts once, touching or not, and so does a broken bond whose faces still mate;
  // a pair whose bond broke since the rebuild only when it touches.
  for (std::size_t b = 0; b < bi_.size(); ++b)
    if (bstate_[b] == BondState::Intact || bstate_[b] == BondState::Interface || touching(p_, bi_[b], bj_[b])) {
      ++c[bi_[b]]; ++c[bj_[b]];
    }
  return c;
}

EnergyAccount World::energy() const {
  EnergyAccount e = energy_;
  e.kinetic = e.contact_strain = e.bond_strain = 0.0;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const double inertia = 1.0 / p_.inv_inertia[k];
    e.kinetic += 0.5 * p_.mass[k] * (p_.vx[k] * p_.vx[k] + p_.vy[k] * p_.vy[k]) +
                 0.5 * inertia * p_.omega[k] * p_.omega[k];
  }
  auto pair_strain = [&](std::uint32_t i, std::uint32_t j, double shear) {
    const double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i], rs = p_.radius[i] + p_.radius[j];
    const double overlap = rs - std::sqrt(dx * dx + dy * dy);
    const double kn = pair_normal_stiffness(contact_, p_.radius[i], p_.radius[j]);
    return contact_strain_energy(overlap, shear, kn, kn / contact_.stiffness_ratio);
  };
  for (std::size_t q = 0; q < pi_.size(); ++q) e.contact_strain += pair_strain(pi_[q], pj_[q], pshear_[q]);
  for (std::size_t b = 0; b < bi_.size(); ++b) e.contact_strain += pair_strain(bi_[b], bj_[b], bshear_[b]);
  // The rolling springs (rolling_resistance.hpp), where the model has them.
  auto pair_roll = [&](std::uint32_t i, std::uint32_t j, double moment) {
    const double ri = p_.radius[i], rj = p_.radius[j], rr = ri * rj / (ri + rj);
    return rolling_strain_energy(moment, rolling_stiffness(pair_normal_stiffness(contact_, ri, rj),
                                                           contact_.rolling_friction, rr));
  };
  for (std::size_t q = 0; q < proll_.size(); ++q)
    if (proll_[q] != 0.0) e.contact_strain += pair_roll(pi_[q], pj_[q], proll_[q]);
  for (std::size_t b = 0; b < broll_.size(); ++b)
    if (broll_[b] != 0.0) e.contact_strain += pair_roll(bi_[b], bj_[b], broll_[b]);
  for (std::size_t c = 0; c < wc_roll_.size(); ++c)
    if (wc_roll_[c] != 0.0) {
      const Wall& w = walls_[wc_wall_[c]];
      const double r = p_.radius[wc_p_[c]];
      e.contact_strain += rolling_strain_energy(
          wc_roll_[c], rolling_stiffness(wall_contact_stiffness(w.model, r, w.radius), w.model.rolling_friction,
                                         wall_rolling_radius(r, w.radius)));
    }
  for (std::size_t c = 0; c < wc_p_.size(); ++c) {
    const Wall& w = walls_[wc_wall_[c]];
    const auto k = wc_p_[c];
    const SegmentPoint sp = closest_point_on_segment(w.ax, w.ay, w.bx, w.by, p_.x[k], p_.y[k]);
    const double overlap = p_.radius[k] + w.radius - std::sqrt(sp.d2);  // walls.hpp: r_w = 0 for a line wall
    const double kn = wall_contact_stiffness(w.model, p_.radius[k], w.radius);
    e.contact_strain += contact_strain_energy(overlap, wc_shear_[c], kn, kn / w.model.stiffness_ratio);
  }
  for (std::size_t b = 0; b < bstate_.size(); ++b)
    e.bond_strain += held_energy(bstate_[b], bforces_[b], bprops_[b]);
  return e;
}

std::size_t World::memory_bytes() const {
  std::size_t n = 0;
  auto add = [&](const auto& v) { n += v.capacity() * sizeof(v[0]); };
  for (auto* v : {&p_.x, &p_.y, &p_.vx, &p_.vy, &p_.theta, &p_.omega, &p_.fx, &p_.fy, &p_.torque, &p_.fext_x,
                  &p_.fext_y, &p_.radius, &p_.mass, &p_.inv_mass, &p_.inv_inertia, &pshear_, &proll_, &bshear_, &broll_, &pfx_, &pfy_, &pti_, &ptj_,
                  &bfx_, &bfy_, &bti_, &btj_, &wc_shear_, &wc_roll_, &wc_fx_, &wc_fy_, &wc_torque_, &wc_kn_,
                  &wc_work_, &wc_slip_, &wc_dash_, &unit_slip_, &unit_dash_, &chunk_damp_, &chunk_grav_,
                  &chunk_ext_, &chunk_v2_})
    add(*v);
  add(p_.id); add(index_of_id_); add(pi_); add(pj_); add(pkey_); add(pcoef_); add(touch_list_); add(gstart_);
  add(gentry_); add(wc_touch_);
  add(unit_broken_); add(chunk_bad_); add(bid_a_); add(bid_b_); add(bi_); add(bj_); add(bprops_); add(bforces_); add(bcoef_);
  add(bstate_); add(wc_wall_); add(wc_p_); add(wc_key_); add(broken_);
  return n;
}

std::uint64_t World::state_hash() const {
  std::string bytes;
  for (ParticleId id = 0; id < index_of_id_.size(); ++id) {
    const auto k = index_of_id_[id];
    if (k < 0) continue;
    for (double v : {p_.x[k], p_.y[k], p_.vx[k], p_.vy[k], p_.theta[k], p_.omega[k]}) {
      char buf[sizeof(double)];
      std::memcpy(buf, &v, sizeof v);
      bytes.append(buf, sizeof buf);
    }
  }
  for (std::size_t b = 0; b < bstate_.size(); ++b) bytes.push_back(static_cast<char>(bstate_[b]));
  return fnv1a64(bytes);
}

}  // namespace drillsim::dem
