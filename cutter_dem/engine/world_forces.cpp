// The force phase of a step: particle contacts, parallel bonds (each with its pair's contact) and
// wall contacts, run by every thread of the step's team on its share of the work units, with no
// barrier in between.
// Pairs and bonds inside a block of storage are scattered onto the particles by the block's owner;
// pairs and bonds across blocks, and wall contacts, write per-pair arrays that each particle
// gathers in the motion phase (world_integrate.cpp) — the same additions in the same order for
// any number of threads, hence the same bits.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cutter_dem/engine/bond_batch.hpp"
#include "cutter_dem/engine/chunking.hpp"
#include "cutter_dem/engine/contact_batch.hpp"
#include "cutter_dem/engine/contact_law.hpp"
#include "cutter_dem/engine/pair_kinematics.hpp"
#include "cutter_dem/engine/rolling_resistance.hpp"
#include "cutter_dem/engine/segment_contact.hpp"
#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem {

namespace {

struct PairForce {
  double fx = 0, fy = 0;  // force on i (on j: the opposite), N/m
  double ti = 0, tj = 0;  // torques on i and j: R_i·shear and R_j·shear (shear on i along t), ∓ rolling moment
  double slip = 0, dashpot = 0;  // slip includes the rolling resistance's dissipation
};

/// Steps the rolling spring (rolling_resistance.hpp) of a contact of normal stiffness kn, elastic
/// normal force fn and rolling radius r_roll: updates its state `moment`, adds it to the torques ti
/// (on i) and tj (on j), and its slip to `slip`.
inline void add_rolling(double omega_rel, double kn, double fn, double r_roll, const ContactModel& m, double dt,
                        double& moment, double& ti, double& tj, double& slip) {
  const double kr = rolling_stiffness(kn, m.rolling_friction, r_roll);
  const RollingResponse rr = rolling_resistance(omega_rel, fn, moment, m.rolling_friction, r_roll, kr, dt);
  moment = rr.moment;
  ti += rr.moment;
  tj -= rr.moment;
  slip += rr.slip;
}

/// Spring energy a rolling moment still holds when its contact ends (booked as friction).
inline double released_rolling(double moment, double kn, double mu_r, double r_roll) {
  return rolling_strain_energy(moment, rolling_stiffness(kn, mu_r, r_roll));
}

/// The coefficients of a touching pair from its k_n, c_n cached at the rebuild (the same values
/// `contact_coefficients` gives) and, when the model has one, its shear dashpot.
inline ContactCoefficients cached_coefficients(const Particles& P, std::uint32_t i, std::uint32_t j,
                                               const PairCoefficients& pc, const ContactModel& m) {
  ContactCoefficients c;
  c.kn = pc.kn;
  c.ks = c.kn * (1.0 / m.stiffness_ratio);
  c.friction = m.friction;
  c.cn = pc.cn;
  if (m.shear_damping_ratio > 0.0) {
    const double mi = P.mass[i], mj = P.mass[j], meff = mi * mj / (mi + mj);
    c.cs = 2.0 * m.shear_damping_ratio * std::sqrt(meff * c.ks);
  }
  return c;
}

/// Force of a pair that touches (d² < (R_i + R_j)², decided by the caller); with kRoll, `roll` is its
/// rolling moment state.
template <bool kRoll>
inline PairForce contact_force(const Particles& P, std::uint32_t i, std::uint32_t j, double& shear, double* roll,
                               const PairCoefficients& pc, const ContactModel& m, double dt) {
  const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], d2 = dx * dx + dy * dy;
  const double ri = P.radius[i], rj = P.radius[j], rs = ri + rj;
  const PairKinematics k = pair_kinematics<NormalRounding::Reciprocal>(
      dx, dy, d2, P.vx[j] - P.vx[i], P.vy[j] - P.vy[i], P.omega[i] * ri + P.omega[j] * rj);
  const ContactResponse r = linear_contact(rs - k.d, k.vn, k.vt, shear, cached_coefficients(P, i, j, pc, m), dt);
  shear = r.shear_spring;
  PairForce f{-r.normal * k.nx + r.shear * k.tx, -r.normal * k.ny + r.shear * k.ty, ri * r.shear, rj * r.shear,
              r.slip_energy, r.dashpot_energy};
  if constexpr (kRoll)
    add_rolling(P.omega[i] - P.omega[j], pc.kn, pc.kn * (rs - k.d), ri * rj / rs, m, dt, *roll, f.ti, f.tj, f.slip);
  return f;
}

/// Spring energy a pair's shear state still holds when it stops touching (booked as friction).
inline double released_energy(const Particles& P, std::uint32_t i, std::uint32_t j, double shear,
                              const ContactModel& m, double dt) {
  return linear_contact(0.0, 0.0, 0.0, shear, contact_coefficients(m, P.radius[i], P.radius[j], P.mass[i], P.mass[j]), dt)
      .slip_energy;
}

/// Pass 1 over pairs [begin, end): lists those that touch into touching[0..n) (returns n) — a
/// separate pass, because whether a pair touches is a branch that the law itself would mispredict
/// a third of the time. Pairs that just separated (not touching, shear state left) are listed from
/// the other end, touching[end-begin-1] downwards, with no branch either, then drop their state.
template <bool kTrack, bool kRoll>
inline std::size_t find_touching(const Particles& P, const std::vector<std::uint32_t>& pi,
                                      const std::vector<std::uint32_t>& pj, std::vector<double>& pshear, double* proll,
                                      const std::vector<PairCoefficients>& pcoef, std::size_t begin, std::size_t end,
                                      std::uint32_t* touching, const ContactModel& m, double dt, double* slip) {
  std::size_t n = 0, released = 0;
  std::uint32_t* const last = touching + (end - begin) - 1;
  for (std::size_t q = begin; q < end; ++q) {
    const std::uint32_t i = pi[q], j = pj[q];
    const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], rs = P.radius[i] + P.radius[j];
    const std::size_t touch = dx * dx + dy * dy < rs * rs;
    // Branch-free (whether a pair holds state is unpredictable).
    std::size_t state = static_cast<std::size_t>(pshear[q] != 0.0);
    if constexpr (kRoll) state |= static_cast<std::size_t>(proll[q] != 0.0);
    const std::size_t release = (touch ^ 1u) & state;
    touching[n] = static_cast<std::uint32_t>(q);
    n += touch;
    *(last - released) = static_cast<std::uint32_t>(q);  // n + released <= end - begin: no overlap
    released += release;
  }
  for (std::size_t r = 0; r < released; ++r) {  // the contacts that just ended
    const std::uint32_t q = *(last - r);
    if constexpr (kTrack) *slip += released_energy(P, pi[q], pj[q], pshear[q], m, dt);
    pshear[q] = 0.0;
    if constexpr (kRoll) {
      const double ri = P.radius[pi[q]], rj = P.radius[pj[q]];
      if constexpr (kTrack) *slip += released_rolling(proll[q], pcoef[q].kn, m.rolling_friction, ri * rj / (ri + rj));
      proll[q] = 0.0;
    }
  }
  return n;
}


}  // namespace

void World::compute_pair_coefficients() {
  // the Verlet pairs', then the bonded pairs' contacts
  auto fill = [&](std::vector<PairCoefficients>& out, const std::vector<std::uint32_t>& a,
                  const std::vector<std::uint32_t>& b) {
    out.resize(a.size());
    for (std::size_t q = 0; q < a.size(); ++q) {
      const std::uint32_t i = a[q], j = b[q];
      const ContactCoefficients c = contact_coefficients(contact_, p_.radius[i], p_.radius[j], p_.mass[i], p_.mass[j]);
      out[q] = {c.kn, c.cn};
    }
  };
  fill(pcoef_, pi_, pj_);
  fill(bcoef_, bi_, bj_);
  coefficients_stale_ = false;
}

// Particles are split into a fixed number of contiguous blocks of storage (bands of cells; the
// count depends on N only, never on the thread count). Per particle the additions are: gravity +
// external, in-block contacts, in-block bonds (here), then cross-block contacts, cross-block
// bonds, walls (gathered in the motion phase) — in pair order within each group.
// Work units, each run by one thread: the blocks, then chunks of kListChunk cross pairs, cross
// bonds and wall candidates. Their partial sums are added in unit order by finish_step().
template <bool kTrack, bool kRoll>
void World::forces_kernel(const Team& team) {
  const std::size_t nblock = block_start_.size() - 1;
  const std::size_t ncross = pi_.size() - cross_pair_start_, ncc = chunk_count(ncross, kListChunk);
  const std::size_t nbcross = bi_.size() - cross_bond_start_, nbc = chunk_count(nbcross, kListChunk);
  const std::size_t nwc = wc_p_.size(), nwch = chunk_count(nwc, kListChunk);
  const ContactModel m = contact_;
  const double dt = dt_, gx = settings_.gravity_x, gy = settings_.gravity_y;
  const double bond_beta = settings_.bond_damping_ratio;
  // Rolling moments (rolling_resistance.hpp): arrays sized at the rebuild when anything rolls.
  // (kRoll: the arrays are sized; the two kernels keep the per-pair loops of a non-rolling world as they were.)
  double* const proll = kRoll ? proll_.data() : nullptr;
  double* const broll = kRoll ? broll_.data() : nullptr;
  Particles& P = p_;
  const ContactBatchInput batch_in{P.x.data(),     P.y.data(),    P.vx.data(),   P.vy.data(),
                                   P.omega.data(), P.radius.data(), P.mass.data(), pi_.data(),
                                   pj_.data(),     pcoef_.data(),   pshear_.data()};
  ContactBatchLaw batch_law;
  batch_law.inv_stiffness_ratio = 1.0 / m.stiffness_ratio;
  batch_law.friction = m.friction;
  batch_law.shear_damping_ratio = m.shear_damping_ratio;
  batch_law.dt = dt;
  batch_law.track = kTrack;
  const BondBatchInput bond_in{P.x.data(),        P.y.data(),           P.vx.data(),     P.vy.data(),
                               P.omega.data(),    P.radius.data(),      P.mass.data(),   P.inv_mass.data(),
                               P.inv_inertia.data(), bi_.data(),        bj_.data(),      bcoef_.data(),
                               bshear_.data(),    bprops_.data(),       bforces_.data()};
  BondBatchLaw bond_law;
  bond_law.inv_stiffness_ratio = 1.0 / m.stiffness_ratio;
  bond_law.friction = m.friction;
  bond_law.shear_damping_ratio = m.shear_damping_ratio;
  bond_law.bond_damping_ratio = bond_beta;
  bond_law.dt = dt;
  bond_law.track = kTrack;
  std::vector<PendingCrack>& cracks = pending_cracks_[static_cast<std::size_t>(team.id)];

  // One bonded pair (its bond intact, or broken since the last rebuild): the contact, when the
  // two disks overlap, and the intact bond, on one geometry; fx, fy on i (on j the opposite),
  // torques on i and j. Returns 1 when the bond breaks (marked 2 tensile / 3 shear, recorded by
  // finish_step with the crack position of this step); a bond that breaks carries no force from
  // that step on, its pair's contact goes on.
  // (always_inline: called from two loops, GCC kept it out of line and passed the results through memory)
  auto bonded_pair = [&](std::size_t b, double& fx, double& fy, double& ti, double& tj, double& slip, double& dash)
                         __attribute__((always_inline)) -> int {
    fx = fy = ti = tj = 0.0;
    const std::uint32_t i = bi_[b], j = bj_[b];
    const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], d2 = dx * dx + dy * dy;
    const double ri = P.radius[i], rj = P.radius[j], rs = ri + rj;
    const bool intact = bstate_[b] == BondState::Intact, touching = d2 < rs * rs;
    const bool faces = bstate_[b] == BondState::Interface;  // broken, its faces still mate (bond_interface.hpp)
    if (!touching && bshear_[b] != 0.0) {  // the contact just ended
      if constexpr (kTrack) slip += released_energy(P, i, j, bshear_[b], m, dt);
      bshear_[b] = 0.0;
    }
    if (kRoll && !touching && broll[b] != 0.0) {  // and its rolling spring
      if constexpr (kTrack) slip += released_rolling(broll[b], bcoef_[b].kn, m.rolling_friction, ri * rj / rs);
      broll[b] = 0.0;
    }
    if (!intact && !faces && !touching) return 0;
    const PairKinematics k = pair_kinematics<NormalRounding::Quotient>(
        dx, dy, d2, P.vx[j] - P.vx[i], P.vy[j] - P.vy[i], P.omega[i] * ri + P.omega[j] * rj);
    const double d = k.d, nx = k.nx, ny = k.ny, tx = k.tx, ty = k.ty, vn = k.vn, vt = k.vt;
    double normal = 0.0, shear = 0.0, moment = 0.0;  // on i: -normal n + shear t, torque ri shear + moment
    double roll = 0.0;                                // the contact's rolling moment on i (on j: -roll)
    // The bond's dashpots (bond_law.hpp, bond_dashpot) on an intact bond or on closed faces.
    auto add_dashpot = [&]() __attribute__((always_inline)) {
      const BondDashpot dp = bond_dashpot(bprops_[b], bond_beta, 1.0 / (P.inv_mass[i] + P.inv_mass[j]),
                                          1.0 / (P.inv_inertia[i] + P.inv_inertia[j]), vn, vt, P.omega[j] - P.omega[i],
                                          dt);
      normal += dp.forces.normal;
      shear += dp.forces.shear;
      moment += dp.forces.moment;
      if constexpr (kTrack) dash += dp.energy;
    };
    if (touching) {
      const ContactResponse r =
          linear_contact(rs - d, vn, vt, bshear_[b], cached_coefficients(P, i, j, bcoef_[b], m), dt);
      bshear_[b] = r.shear_spring;
      normal = r.normal;
      shear = r.shear;
      if constexpr (kTrack) { slip += r.slip_energy; dash += r.dashpot_energy; }
      if constexpr (kRoll) {
        double unused = 0.0, e = 0.0;
        add_rolling(P.omega[i] - P.omega[j], bcoef_[b].kn, bcoef_[b].kn * (rs - d), ri * rj / rs, m, dt, broll[b], roll,
                    unused, e);
        if constexpr (kTrack) slip += e;
      }
    }
    int broke = 0;
    if (intact) {
      const BondForces f = update_bond(bforces_[b], bprops_[b], vn, vt, P.omega[j] - P.omega[i], dt);
      bforces_[b] = f;
      const BondFailure fail = surely_intact(f, bprops_[b]) ? BondFailure::None : bond_failure(f, bprops_[b]);
      if (fail == BondFailure::None) {
        normal += f.normal;
        shear += f.shear;
        moment = f.moment;
        if (bond_beta > 0.0) add_dashpot();
      } else {
        bstate_[b] = broke_state(fail);
        // Midpoint of the gap (or overlap) between the two surfaces, on the line of centres.
        const double s = d > 0.0 ? (ri + 0.5 * (d - ri - rj)) / d : 0.0;
        cracks.push_back({b, P.x[i] + s * dx, P.y[i] + s * dy});
        broke = 1;
      }
    }
    if (faces) {
      // The bond's elastic measures go on (normal, moment); the faces carry their compressive part
      // and a friction-capped shear spring (bond_interface.hpp).
      const BondForces prev = bforces_[b];
      BondForces f = update_bond(prev, bprops_[b], vn, vt, P.omega[j] - P.omega[i], dt);
      const InterfaceLoad load = interface_load(f.normal, f.moment, bprops_[b]);
      const InterfaceShear is = interface_shear(prev.shear, load.normal, vt, dt, bprops_[b], interface_.friction);
      f.shear = is.shear;
      if constexpr (kTrack) slip += is.slip_energy;
      if (interface_opening(f.normal, f.moment, bprops_[b]) > interface_.opening_limit * bprops_[b].radius) {
        // The faces have parted: a plain contact from now on (what the shear spring held is released).
        if constexpr (kTrack) slip += 0.5 * f.shear * f.shear / bprops_[b].ks_area;
        bstate_[b] = BondState::Broken;
        bforces_[b] = {};
      } else {
        bforces_[b] = f;
        normal += load.normal;
        shear += f.shear;
        moment = load.moment;
        if (bond_beta > 0.0 && load.normal > 0.0) add_dashpot();
      }
    }
    fx = -normal * nx + shear * tx;
    fy = -normal * ny + shear * ty;
    ti = ri * shear + moment;
    tj = rj * shear - moment;
    if constexpr (kRoll) { ti += roll; tj -= roll; }
    return broke;
  };

  // Bonds [first, last) (not kRoll): the batch (bond_batch.hpp) for every pair whose bond is intact and
  // surely stays so, the scalar bonded pair for the others; then each pair's forces go to emit(b, fx,
  // fy, ti, tj), in bond order. The energies the batch gives are added in the scalar pair's order
  // (contact slip; contact dashpot, then bond dashpot); where the scalar pair adds nothing the batch
  // gives +0, which leaves a sum that is never −0 unchanged (the same bits).
  auto bonds_batched = [&](std::size_t first, std::size_t last, int& broken, double& slip, double& dash, auto&& emit)
                           __attribute__((always_inline)) {
    BondBatchOutput out;
    for (std::size_t b0 = first; b0 < last; b0 += kBondBatch) {
      const std::size_t nb = std::min(kBondBatch, last - b0);
      intact_bond_forces(bond_in, bond_law, b0, nb, out);
      for (std::size_t s = 0; s < nb; ++s) {
        const std::size_t b = b0 + s;
        double fx, fy, ti, tj;
        if (bstate_[b] == BondState::Intact && out.ok[s] != 0) {
          bshear_[b] = out.spring[s];
          bforces_[b] = {out.normal[s], out.shear[s], out.moment[s]};
          fx = out.fx[s]; fy = out.fy[s]; ti = out.ti[s]; tj = out.tj[s];
          if constexpr (kTrack) { slip += out.slip[s]; dash += out.dash_contact[s]; dash += out.dash_bond[s]; }
        } else {
          broken += bonded_pair(b, fx, fy, ti, tj, slip, dash);
        }
        emit(b, fx, fy, ti, tj);
      }
    }
  };

  team.share(nblock, [&](std::size_t blk) {
    for (std::size_t k = block_start_[blk]; k < block_start_[blk + 1]; ++k) {
      P.fx[k] = P.mass[k] * gx + P.fext_x[k];
      P.fy[k] = P.mass[k] * gy + P.fext_y[k];
      P.torque[k] = 0.0;
    }
    double slip = 0.0, dash = 0.0;
    std::uint32_t* touching = touch_list_.data() + block_pair_start_[blk];
    const std::size_t nt = find_touching<kTrack, kRoll>(P, pi_, pj_, pshear_, proll, pcoef_, block_pair_start_[blk],
                                                 block_pair_start_[blk + 1], touching, m, dt, &slip);
    // Pairs come sorted by i (and j > i): i's own pairs are one run, after every pair in which it
    // is j, so its sums are kept in registers over the run — the same additions in the same order.
    std::uint32_t cur = 0;
    double ax = 0.0, ay = 0.0, at = 0.0;
    bool open = false;
    if constexpr (kRoll) {
      for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t q = touching[t], i = pi_[q], j = pj_[q];
        if (!open || i != cur) {
          if (open) { P.fx[cur] = ax; P.fy[cur] = ay; P.torque[cur] = at; }
          cur = i; open = true;
          ax = P.fx[i]; ay = P.fy[i]; at = P.torque[i];
        }
        const PairForce f = contact_force<kRoll>(P, i, j, pshear_[q], proll + q, pcoef_[q], m, dt);
        ax += f.fx; ay += f.fy; at += f.ti;
        P.fx[j] -= f.fx; P.fy[j] -= f.fy; P.torque[j] += f.tj;
        if constexpr (kTrack) { slip += f.slip; dash += f.dashpot; }
      }
    } else {
      // The law on batches of touching pairs (contact_batch.hpp: vectorised, the same bits), each
      // batch then scattered in pair order.
      ContactBatchOutput out;
      for (std::size_t t0 = 0; t0 < nt; t0 += kContactBatch) {
        const std::size_t nb = std::min(kContactBatch, nt - t0);
        touching_pair_forces(batch_in, batch_law, touching + t0, nb, out);
        for (std::size_t s = 0; s < nb; ++s) {
          const std::uint32_t q = touching[t0 + s], i = pi_[q], j = pj_[q];
          if (!open || i != cur) {
            if (open) { P.fx[cur] = ax; P.fy[cur] = ay; P.torque[cur] = at; }
            cur = i; open = true;
            ax = P.fx[i]; ay = P.fy[i]; at = P.torque[i];
          }
          pshear_[q] = out.spring[s];
          const double fx = out.fx[s], fy = out.fy[s];
          ax += fx; ay += fy; at += out.ti[s];
          P.fx[j] -= fx; P.fy[j] -= fy; P.torque[j] += out.tj[s];
          if constexpr (kTrack) { slip += out.slip[s]; dash += out.dash[s]; }
        }
      }
    }
    if (open) { P.fx[cur] = ax; P.fy[cur] = ay; P.torque[cur] = at; }
    // (A register run over the lower partner, as for the pairs, was measured slower: a grain is
    // the lower partner of only one or two bonds, so the run breaks at a mispredicted branch.)
    int broken = 0;
    auto scatter = [&](std::size_t b, double fx, double fy, double ti, double tj) __attribute__((always_inline)) {
      const std::uint32_t i = bi_[b], j = bj_[b];
      P.fx[i] += fx; P.fy[i] += fy; P.torque[i] += ti;
      P.fx[j] -= fx; P.fy[j] -= fy; P.torque[j] += tj;
    };
    if constexpr (kRoll) {
      for (std::size_t b = block_bond_start_[blk]; b < block_bond_start_[blk + 1]; ++b) {
        double fx, fy, ti, tj;
        broken += bonded_pair(b, fx, fy, ti, tj, slip, dash);
        scatter(b, fx, fy, ti, tj);
      }
    } else {
      bonds_batched(block_bond_start_[blk], block_bond_start_[blk + 1], broken, slip, dash, scatter);
    }
    unit_slip_[blk] = slip; unit_dash_[blk] = dash; unit_broken_[blk] = broken;
  });
  std::size_t unit = nblock;
  team.share(ncc, [&](std::size_t ch) {
    double slip = 0.0, dash = 0.0;
    const std::size_t begin = cross_pair_start_ + ch * kListChunk;
    const std::size_t end = cross_pair_start_ + std::min(ncross, (ch + 1) * kListChunk);
    for (std::size_t q = begin; q < end; ++q) {
      const std::size_t c = q - cross_pair_start_;
      pfx_[c] = pfy_[c] = pti_[c] = ptj_[c] = 0.0;
    }
    std::uint32_t* touching = touch_list_.data() + begin;
    const std::size_t nt = find_touching<kTrack, kRoll>(P, pi_, pj_, pshear_, proll, pcoef_, begin, end, touching, m, dt, &slip);
    if constexpr (kRoll) {
      for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t q = touching[t];
        const std::size_t c = q - cross_pair_start_;
        const PairForce f = contact_force<kRoll>(P, pi_[q], pj_[q], pshear_[q], proll + q, pcoef_[q], m, dt);
        pfx_[c] = f.fx; pfy_[c] = f.fy; pti_[c] = f.ti; ptj_[c] = f.tj;
        if constexpr (kTrack) { slip += f.slip; dash += f.dashpot; }
      }
    } else {
      ContactBatchOutput out;
      for (std::size_t t0 = 0; t0 < nt; t0 += kContactBatch) {
        const std::size_t nb = std::min(kContactBatch, nt - t0);
        touching_pair_forces(batch_in, batch_law, touching + t0, nb, out);
        for (std::size_t s = 0; s < nb; ++s) {
          const std::uint32_t q = touching[t0 + s];
          const std::size_t c = q - cross_pair_start_;
          pshear_[q] = out.spring[s];
          pfx_[c] = out.fx[s]; pfy_[c] = out.fy[s]; pti_[c] = out.ti[s]; ptj_[c] = out.tj[s];
          if constexpr (kTrack) { slip += out.slip[s]; dash += out.dash[s]; }
        }
      }
    }
    unit_slip_[unit + ch] = slip; unit_dash_[unit + ch] = dash; unit_broken_[unit + ch] = 0;
  });
  unit += ncc;
  team.share(nbc, [&](std::size_t ch) {
    int broken = 0;
    double slip = 0.0, dash = 0.0;
    const std::size_t end = std::min(nbcross, (ch + 1) * kListChunk);
    if constexpr (kRoll) {
      for (std::size_t c = ch * kListChunk; c < end; ++c)
        broken += bonded_pair(cross_bond_start_ + c, bfx_[c], bfy_[c], bti_[c], btj_[c], slip, dash);
    } else {
      bonds_batched(cross_bond_start_ + ch * kListChunk, cross_bond_start_ + end, broken, slip, dash,
                    [&](std::size_t b, double fx, double fy, double ti, double tj) __attribute__((always_inline)) {
                      const std::size_t c = b - cross_bond_start_;
                      bfx_[c] = fx; bfy_[c] = fy; bti_[c] = ti; btj_[c] = tj;
                    });
    }
    unit_slip_[unit + ch] = slip; unit_dash_[unit + ch] = dash; unit_broken_[unit + ch] = broken;
  });
  unit += nbc;
  // Wall contacts: results per candidate, summed onto walls and bodies in candidate order by
  // finish_step() and onto particles by the motion phase.
  team.share(nwch, [&](std::size_t ch) {
    const std::size_t end = std::min(nwc, (ch + 1) * kListChunk);
    for (std::size_t c = ch * kListChunk; c < end; ++c) {
      const Wall& w = walls_[wc_wall_[c]];
      const std::uint32_t k = wc_p_[c];
      wc_touch_[c] = 0;
      wc_slip_[c] = wc_dash_[c] = 0.0;
      const SegmentPoint sp = closest_point_on_segment(w.ax, w.ay, w.bx, w.by, P.x[k], P.y[k]);  // particle -> wall
      const bool corner_elsewhere = corner_belongs_elsewhere(w, sp.s_unclamped, P.x[k], P.y[k]);
      // A wall with a radius (walls.hpp: a capsule, or a disk) is met at R + r_w with the disk-disk
      // law; a line wall (r_w = 0) at R, with R as both radii (the same bits as before the option).
      const double r = P.radius[k], rw = w.radius, reach = r + rw, rj = wall_partner_radius(r, rw);
      if (corner_elsewhere || sp.d2 >= reach * reach) {
        if (wc_shear_[c] != 0.0) {
          const ContactCoefficients cc = contact_coefficients(w.model, r, rj, P.mass[k], kWallMass);
          wc_slip_[c] = linear_contact(0.0, 0.0, 0.0, wc_shear_[c], cc, dt).slip_energy;
          wc_shear_[c] = 0.0;
        }
        if (!wc_roll_.empty() && wc_roll_[c] != 0.0) {
          wc_slip_[c] += released_rolling(wc_roll_[c], wall_contact_stiffness(w.model, r, rw), w.model.rolling_friction,
                                          wall_rolling_radius(r, rw));
          wc_roll_[c] = 0.0;
        }
        continue;
      }
      // The disk is partner i, the wall's closest point partner j (which does not turn).
      const PairKinematics kin = pair_kinematics<NormalRounding::Quotient>(sp.dx, sp.dy, sp.d2, w.vx - P.vx[k],
                                                                           w.vy - P.vy[k], P.omega[k] * r);
      const ContactCoefficients cc = contact_coefficients(w.model, r, rj, P.mass[k], kWallMass);
      const ContactResponse res = linear_contact(reach - kin.d, kin.vn, kin.vt, wc_shear_[c], cc, dt);
      wc_shear_[c] = res.shear_spring;
      const double fx = -res.normal * kin.nx + res.shear * kin.tx, fy = -res.normal * kin.ny + res.shear * kin.ty;
      wc_touch_[c] = 1;
      wc_fx_[c] = fx; wc_fy_[c] = fy; wc_torque_[c] = r * res.shear;
      double roll_slip = 0.0;
      if (w.model.rolling_friction > 0.0) {  // the wall does not turn: ω_rel = ω of the grain
        double unused = 0.0;
        add_rolling(P.omega[k], cc.kn, cc.kn * (reach - kin.d), wall_rolling_radius(r, rw), w.model, dt, wc_roll_[c],
                    wc_torque_[c], unused, roll_slip);
      }
      wc_kn_[c] = cc.kn;
      wc_work_[c] = (fx * w.vx + fy * w.vy) * dt;
      wc_slip_[c] = res.slip_energy + roll_slip; wc_dash_[c] = res.dashpot_energy;
    }
  });
}

void World::force_phase(const Team& team) {
  const bool roll = !proll_.empty() || !broll_.empty();  // sized at the rebuild when anything rolls
  if (settings_.track_energy) roll ? forces_kernel<true, true>(team) : forces_kernel<true, false>(team);
  else roll ? forces_kernel<false, true>(team) : forces_kernel<false, false>(team);
  if (settings_.relative_damping && settings_.local_damping != 0.0 && nstart_.size() == p_.size() + 1)
    relative_velocity_pass(team);
}

void World::record_broken_bonds() {
  // Ascending bond order, whichever thread found them.
  std::vector<PendingCrack>& all = pending_cracks_[0];
  for (std::size_t t = 1; t < pending_cracks_.size(); ++t) {
    all.insert(all.end(), pending_cracks_[t].begin(), pending_cracks_[t].end());
    pending_cracks_[t].clear();
  }
  std::sort(all.begin(), all.end(), [](const PendingCrack& a, const PendingCrack& b) { return a.bond < b.bond; });
  for (const PendingCrack& c : all) {
    const std::size_t b = c.bond;
    BrokenBond r;
    r.time = time_;
    r.x = c.x;
    r.y = c.y;
    r.mode = bstate_[b] == BondState::BrokeTensile ? BondFailure::Tensile : BondFailure::Shear;
    r.a = bid_a_[b];
    r.b = bid_b_[b];
    r.energy = bond_strain_energy(bforces_[b], bprops_[b]);
    if (interface_.enabled) {
      // The faces stay (bond_interface.hpp): the bond's elastic measures are kept, its shear is
      // capped by the faces' friction at once, and the crack takes what the faces do not hold.
      BondForces f = bforces_[b];
      const InterfaceLoad load = interface_load(f.normal, f.moment, bprops_[b]);
      f.shear = std::clamp(f.shear, -interface_.friction * load.normal, interface_.friction * load.normal);
      r.energy -= interface_energy(f, bprops_[b]);
      bstate_[b] = BondState::Interface;
      bforces_[b] = f;
    } else {
      bstate_[b] = BondState::Broken;
      bforces_[b] = {};
    }
    energy_.broken_bonds += r.energy;
    broken_.push_back(r);
  }
  all.clear();
}

/// True when a disk whose projection on wall w is at s (0 at a, 1 at b, unclamped) is nearest to a
/// corner that another wall of the polygon carries (walls.hpp, joined_at_a/b): a corner belongs to
/// the wall that starts there, and only for a disk beyond the end of the wall that ends there.
bool World::corner_belongs_elsewhere(const Wall& w, double s, double px, double py) const {
  if (s >= 1.0) return w.joined_at_b >= 0;
  if (s > 0.0 || w.joined_at_a < 0) return false;
  const Wall& n = walls_[static_cast<std::size_t>(w.joined_at_a)];
  return segment_parameter(n.ax, n.ay, n.bx, n.by, px, py, 1.0) < 1.0;  // the other wall's side is nearer: it carries the contact
}

}  // namespace drillsim::dem
