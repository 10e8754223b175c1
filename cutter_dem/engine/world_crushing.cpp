// Crushable grains in the world (grain_crushing.hpp for the laws): find the grains loaded beyond
// their strength, replace each by three fragments, rebuild, and book the energy jump.
#include <algorithm>
#include <cmath>

#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem {

namespace {
/// The largest compressive normal force on each grain (storage order) and the unit direction from
/// its centre toward that contact.
struct LargestForces {
  std::vector<double> force, ux, uy;
  explicit LargestForces(std::size_t n) : force(n, 0.0), ux(n, 1.0), uy(n, 0.0) {}
  void consider(std::size_t k, double f, double dx, double dy) {
    if (f > force[k]) { force[k] = f; ux[k] = dx; uy[k] = dy; }
  }
};
}  // namespace

std::size_t World::crush_grains(const GrainCrushing& c) {
  if (!c.enabled() || !prepared_ || p_.size() == 0) return 0;
  const std::size_t n = p_.size();
  LargestForces lf(n);
  // A pair: its contact's elastic normal force k_n·overlap, plus an intact bond's compression (the
  // bond is in parallel with the contact: together they carry the pair's normal load).
  auto pair = [&](std::uint32_t i, std::uint32_t j, double bond_compression) {
    const double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i], d = std::sqrt(dx * dx + dy * dy);
    if (d <= 0.0) return;
    const double overlap = p_.radius[i] + p_.radius[j] - d;
    const double f = (overlap > 0.0 ? pair_normal_stiffness(contact_, p_.radius[i], p_.radius[j]) * overlap : 0.0) +
                     bond_compression;
    if (f <= 0.0) return;
    lf.consider(i, f, dx / d, dy / d);
    lf.consider(j, f, -dx / d, -dy / d);
  };
  for (std::size_t q = 0; q < pi_.size(); ++q) pair(pi_[q], pj_[q], 0.0);
  for (std::size_t b = 0; b < bi_.size(); ++b)
    pair(bi_[b], bj_[b],
         bstate_[b] == BondState::Intact      ? std::max(0.0, bforces_[b].normal)
         : bstate_[b] == BondState::Interface ? interface_load(bforces_[b].normal, bforces_[b].moment, bprops_[b]).normal
                                              : 0.0);
  // Walls: the last step's force on the grain (it points away from the wall).
  for (std::size_t w = 0; w < wc_p_.size(); ++w) {
    if (!wc_touch_[w]) continue;
    const double f = std::hypot(wc_fx_[w], wc_fy_[w]);
    if (f > 0.0) lf.consider(wc_p_[w], f, -wc_fx_[w] / f, -wc_fy_[w] / f);
  }

  if (generation_of_id_.size() < next_id_) generation_of_id_.resize(next_id_, 0);
  std::vector<std::size_t> crush;
  for (std::size_t k = 0; k < n; ++k)
    if (generation_of_id_[p_.id[k]] < c.generations &&
        diametral_tensile_stress(lf.force[k], p_.radius[k]) >= grain_crushing_strength(c, p_.radius[k]))
      crush.push_back(k);
  if (crush.empty()) return 0;
  std::sort(crush.begin(), crush.end(), [&](std::size_t a, std::size_t b) { return p_.id[a] < p_.id[b]; });

  // The jump in stored energy (the parent's kinetic energy, its contacts' and bonds' strain, less
  // its fragments') is the crushing's: removed grains leaving in the same rebuild cancel out.
  const double before = energy().stored() + energy_.removed;
  if (crushing_id_.size() < next_id_ + 3 * crush.size()) crushing_id_.resize(next_id_ + 3 * crush.size(), 0);
  for (std::size_t k : crush) {
    const ParticleId parent = p_.id[k];
    const double x = p_.x[k], y = p_.y[k], r = p_.radius[k], vx = p_.vx[k], vy = p_.vy[k], w = p_.omega[k];
    const double rho = p_.mass[k] / (3.14159265358979323846 * r * r), theta = p_.theta[k];
    const std::uint8_t gen = generation_of_id_[parent];
    const double rf = fragment_radius(r), rhof = fragment_density(rho, r);
    for (const Fragment& f : fragment_layout(x, y, r, std::atan2(lf.uy[k], lf.ux[k]) + 0.5 * 3.14159265358979323846)) {
      const ParticleId id = add_particle(f.x, f.y, rf, rhof);
      const std::size_t s = p_.size() - 1;
      p_.vx[s] = vx - w * (f.y - y);
      p_.vy[s] = vy + w * (f.x - x);
      p_.omega[s] = w;
      p_.theta[s] = theta;
      generation_of_id_.resize(next_id_, 0);
      generation_of_id_[id] = static_cast<std::uint8_t>(gen + 1);
    }
    crushing_id_[parent] = 1;
    remove_particle(parent);
  }
  rebuild();
  coefficients_stale_ = true;
  const double after = energy().stored() + energy_.removed;
  energy_.crushing += before - after;
  crushed_total_ += crush.size();
  return crush.size();
}

}  // namespace drillsim::dem
