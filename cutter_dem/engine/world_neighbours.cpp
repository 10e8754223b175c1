// The neighbour stage: cell grid + Verlet list with a skin (O(N)), re-sorting particles into cell
// order, carrying contact state over by pair key, removing particles and broken bonds, and the
// critical timestep. Runs only when something has moved more than allowed by the skin.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/error.hpp"
#include "cutter_dem/engine/chunking.hpp"
#include "cutter_dem/engine/gather_kind.hpp"
#include "cutter_dem/engine/permute_in_place.hpp"
#include "cutter_dem/engine/world.hpp"
#include "cutter_dem/engine/rolling_resistance.hpp"
#include "cutter_dem/engine/segment_contact.hpp"

namespace drillsim::dem {

namespace {
/// Sorted (key, state) pairs: the state to carry across a rebuild.
using Carried = std::vector<std::pair<PairKey, double>>;

double find_carried(const Carried& c, PairKey key) {
  const auto it = std::lower_bound(c.begin(), c.end(), key, [](const auto& e, PairKey k) { return e.first < k; });
  return (it != c.end() && it->first == key) ? it->second : 0.0;
}

double segment_distance2(const Wall& w, double px, double py) {
  return closest_point_on_segment(w.ax, w.ay, w.bx, w.by, px, py).d2;
}
}  // namespace

bool World::needs_rebuild() const {
  if (rebuild_requested_) return true;
  const double d = disp_bound_;
  if (2.0 * d > skin_) return true;
  double wd = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const double dx = walls_[w].ax - wall_ax0_[w], dy = walls_[w].ay - wall_ay0_[w];
    wd = std::max(wd, std::sqrt(dx * dx + dy * dy));
  }
  return d + wd > skin_;
}

void World::rebuild() {
  // State to carry over, keyed by ids (storage indices are about to change).
  Carried contacts, wall_contacts, roll_states, wall_roll_states;
  for (std::size_t q = 0; q < pi_.size(); ++q)
    if (pshear_[q] != 0.0) contacts.emplace_back(pkey_[q], pshear_[q]);
  // Bonded pairs' contacts, intact or broken since the last rebuild (a pair is in one list only).
  for (std::size_t b = 0; b < bshear_.size(); ++b)
    if (bshear_[b] != 0.0) contacts.emplace_back(pair_key(bid_a_[b], bid_b_[b]), bshear_[b]);
  for (std::size_t c = 0; c < wc_p_.size(); ++c)
    if (wc_shear_[c] != 0.0) wall_contacts.emplace_back(wc_key_[c], wc_shear_[c]);
  // The rolling moments likewise (arrays empty when nothing rolls).
  for (std::size_t q = 0; q < proll_.size(); ++q)
    if (proll_[q] != 0.0) roll_states.emplace_back(pkey_[q], proll_[q]);
  for (std::size_t b = 0; b < broll_.size(); ++b)
    if (broll_[b] != 0.0) roll_states.emplace_back(pair_key(bid_a_[b], bid_b_[b]), broll_[b]);
  for (std::size_t c = 0; c < wc_roll_.size(); ++c)
    if (wc_roll_[c] != 0.0) wall_roll_states.emplace_back(wc_key_[c], wc_roll_[c]);
  for (Carried* list : {&contacts, &wall_contacts, &roll_states, &wall_roll_states}) std::sort(list->begin(), list->end());

  remove_pending_particles();
  if (p_.size() == 0) {
    pi_.clear(); pj_.clear(); pkey_.clear(); pshear_.clear(); wc_p_.clear(); wc_wall_.clear(); wc_key_.clear();
    wc_shear_.clear(); bi_.clear(); bj_.clear(); bshear_.clear(); proll_.clear(); broll_.clear(); wc_roll_.clear();
    partition_into_blocks(); build_gather_lists(); build_neighbour_lists();
    compute_pair_coefficients(); dt_critical_ = std::numeric_limits<double>::infinity();
    if (settings_.fixed_timestep > 0) dt_ = settings_.fixed_timestep;
    rebuild_requested_ = false;
    return;
  }
  r_min_ = *std::min_element(p_.radius.begin(), p_.radius.end());
  r_max_ = *std::max_element(p_.radius.begin(), p_.radius.end());
  skin_ = settings_.skin > 0.0 ? settings_.skin : 0.25 * r_min_;

  parallel_ = p_.size() >= settings_.min_parallel_particles;
  sort_into_cells();
  order_bonds_by_storage();
  build_pairs();
  partition_into_blocks();
  pshear_.resize(pi_.size());
  for (std::size_t q = 0; q < pi_.size(); ++q) pshear_[q] = contacts.empty() ? 0.0 : find_carried(contacts, pkey_[q]);
  bshear_.resize(bi_.size());
  for (std::size_t b = 0; b < bi_.size(); ++b)
    bshear_[b] = contacts.empty() ? 0.0 : find_carried(contacts, pair_key(bid_a_[b], bid_b_[b]));

  build_wall_candidates();
  wc_shear_.resize(wc_p_.size());
  for (std::size_t c = 0; c < wc_p_.size(); ++c)
    wc_shear_[c] = wall_contacts.empty() ? 0.0 : find_carried(wall_contacts, wc_key_[c]);
  const bool rolling = rolls();
  proll_.assign(rolling ? pi_.size() : 0, 0.0);
  broll_.assign(rolling ? bi_.size() : 0, 0.0);
  wc_roll_.assign(rolling ? wc_p_.size() : 0, 0.0);
  if (!roll_states.empty()) {
    for (std::size_t q = 0; q < proll_.size(); ++q) proll_[q] = find_carried(roll_states, pkey_[q]);
    for (std::size_t b = 0; b < broll_.size(); ++b) broll_[b] = find_carried(roll_states, pair_key(bid_a_[b], bid_b_[b]));
  }
  if (!wall_roll_states.empty())
    for (std::size_t c = 0; c < wc_roll_.size(); ++c) wc_roll_[c] = find_carried(wall_roll_states, wc_key_[c]);

  build_gather_lists();
  build_neighbour_lists();
  compute_pair_coefficients();
  compute_timestep();

  wall_ax0_.resize(walls_.size());
  wall_ay0_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    wall_ax0_[w] = walls_[w].ax;
    wall_ay0_[w] = walls_[w].ay;
  }
  disp_bound_ = 0.0;
  rebuild_requested_ = false;
  ++rebuilds_;
}

void World::remove_pending_particles() {
  // Broken bonds leave for good (the bonds kept are intact, or broken with their faces still
  // mating: bond_interface.hpp; a bond broken in the step just ended was recorded already).
  std::size_t kept = 0;
  for (std::size_t b = 0; b < bstate_.size(); ++b) {
    if (bstate_[b] == BondState::Broken) continue;
    bid_a_[kept] = bid_a_[b]; bid_b_[kept] = bid_b_[b]; bprops_[kept] = bprops_[b];
    bforces_[kept] = bforces_[b]; bstate_[kept] = bstate_[b]; ++kept;
  }
  bid_a_.resize(kept); bid_b_.resize(kept); bprops_.resize(kept); bforces_.resize(kept); bstate_.resize(kept);

  std::vector<std::uint8_t> remove(p_.size(), 0);
  bool any = false;
  for (ParticleId id : pending_removal_) {
    const auto k = index_of(id);
    if (k >= 0) { remove[k] = 1; any = true; }
  }
  pending_removal_.clear();
  const WorldSettings& s = settings_;
  if (s.domain_max_x > s.domain_min_x && s.domain_max_y > s.domain_min_y)
    for (std::size_t k = 0; k < p_.size(); ++k)
      if (!(p_.x[k] >= s.domain_min_x && p_.x[k] <= s.domain_max_x && p_.y[k] >= s.domain_min_y &&
            p_.y[k] <= s.domain_max_y)) {
        remove[k] = 1; any = true;
      }
  if (!any) return;
  std::vector<std::uint32_t> order;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    if (!remove[k]) { order.push_back(static_cast<std::uint32_t>(k)); continue; }
    const bool crushed = is_crushing(p_.id[k]);
    if (!crushed) {
      removed_ids_.push_back(p_.id[k]);
      ++removed_total_;
      energy_.removed += 0.5 * p_.mass[k] * (p_.vx[k] * p_.vx[k] + p_.vy[k] * p_.vy[k]) +
                         0.5 / p_.inv_inertia[k] * p_.omega[k] * p_.omega[k];
    }
    index_of_id_[p_.id[k]] = -1;
  }
  // Bonds to removed particles go too (their strain energy leaves with them).
  kept = 0;
  for (std::size_t b = 0; b < bstate_.size(); ++b) {
    if (index_of(bid_a_[b]) < 0 || index_of(bid_b_[b]) < 0) {
      if (!is_crushing(bid_a_[b]) && !is_crushing(bid_b_[b])) energy_.removed += held_energy(bstate_[b], bforces_[b], bprops_[b]);
      continue;
    }
    bid_a_[kept] = bid_a_[b]; bid_b_[kept] = bid_b_[b]; bprops_[kept] = bprops_[b];
    bforces_[kept] = bforces_[b]; bstate_[kept] = bstate_[b]; ++kept;
  }
  bid_a_.resize(kept); bid_b_.resize(kept); bprops_.resize(kept); bforces_.resize(kept); bstate_.resize(kept);
  p_.permute(order);
  for (std::size_t k = 0; k < p_.size(); ++k) index_of_id_[p_.id[k]] = static_cast<std::int64_t>(k);
}

void World::sort_into_cells() {
  const std::size_t n = p_.size();
  double xmin = p_.x[0], xmax = p_.x[0], ymin = p_.y[0], ymax = p_.y[0];
  for (std::size_t k = 1; k < n; ++k) {
    xmin = std::min(xmin, p_.x[k]); xmax = std::max(xmax, p_.x[k]);
    ymin = std::min(ymin, p_.y[k]); ymax = std::max(ymax, p_.y[k]);
  }
  if (!std::isfinite(xmin + xmax + ymin + ymax))
    throw SimulationError(fmt::format("step {}, t = {:.6g} s: particle positions are not finite (diverged); "
                                      "likely cause: a timestep too large for the stiffness",
                                      steps_, time_));
  CellGrid& g = grid_;
  g.h = 2.0 * r_max_ + skin_;
  // A few particles far away must not make the grid huge: keep at most ~4 cells per particle.
  const double area = (xmax - xmin + g.h) * (ymax - ymin + g.h);
  g.h = std::max(g.h, std::sqrt(area / (4.0 * static_cast<double>(n) + 16.0)));
  g.x0 = xmin; g.y0 = ymin;
  g.nx = static_cast<long>((xmax - xmin) / g.h) + 1;
  g.ny = static_cast<long>((ymax - ymin) / g.h) + 1;
  const std::size_t ncell = static_cast<std::size_t>(g.nx * g.ny);
  std::vector<std::uint32_t> cell(n);
  g.start.assign(ncell + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    cell[k] = static_cast<std::uint32_t>(g.cell_y(p_.y[k]) * g.nx + g.cell_x(p_.x[k]));
    ++g.start[cell[k] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) g.start[c + 1] += g.start[c];
  std::vector<std::uint32_t> order(n), fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) order[fill[cell[k]]++] = static_cast<std::uint32_t>(k);  // stable
  p_.permute(order);
  for (std::size_t k = 0; k < n; ++k) index_of_id_[p_.id[k]] = static_cast<std::int64_t>(k);
  for (std::size_t b = 0; b < bid_a_.size(); ++b) {
    bi_.resize(bid_a_.size()); bj_.resize(bid_a_.size());
    bi_[b] = static_cast<std::uint32_t>(index_of_id_[bid_a_[b]]);
    bj_[b] = static_cast<std::uint32_t>(index_of_id_[bid_b_[b]]);
  }
  bi_.resize(bid_a_.size()); bj_.resize(bid_a_.size());
}

void World::order_bonds_by_storage() {
  // By the lower partner's storage slot, then the higher's: the bond loop then walks the
  // particle arrays forwards, as the pair loop does (bonds come in the order they were made).
  const std::size_t nb = bi_.size();
  std::vector<std::uint64_t> key(nb);
  for (std::size_t b = 0; b < nb; ++b)
    key[b] = (static_cast<std::uint64_t>(std::min(bi_[b], bj_[b])) << 32) | std::max(bi_[b], bj_[b]);
  std::vector<std::uint32_t> order(nb);
  for (std::size_t b = 0; b < nb; ++b) order[b] = static_cast<std::uint32_t>(b);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  for (std::size_t b = 1; b < nb; ++b)
    if (key[order[b]] == key[order[b - 1]])
      throw SimulationError(fmt::format("particles {} and {} are bonded twice (add_bond called twice for one pair)",
                                        bid_a_[order[b]], bid_b_[order[b]]));
  std::vector<bool> done;  // permute_in_place: no copy of each array beside it (issue 17 item 4)
  auto apply = [&order, &done](auto& v) { permute_in_place(v, order, done); };
  apply(bi_); apply(bj_); apply(bid_a_); apply(bid_b_); apply(bprops_); apply(bforces_); apply(bstate_);
}

void World::build_pairs() {
  const CellGrid& g = grid_;
  const std::size_t n = p_.size();
  pi_.clear(); pj_.clear();
  pi_.reserve(3 * n); pj_.reserve(3 * n);
  // Bonded partners of each particle (the later one in storage): such a pair is left out of the
  // Verlet list, its contact is computed with its bond. Bonds are sorted by (lower, higher) slot
  // (order_bonds_by_storage), so each particle's partners are one run of the bond arrays.
  std::vector<std::uint32_t> bstart(n + 1, 0);
  for (std::size_t b = 0; b < bi_.size(); ++b) ++bstart[std::min(bi_[b], bj_[b]) + 1];
  for (std::size_t k = 0; k < n; ++k) bstart[k + 1] += bstart[k];
  auto bonded = [&](std::uint32_t i, std::uint32_t j) {  // i < j
    for (std::uint32_t b = bstart[i]; b < bstart[i + 1]; ++b)
      if (std::max(bi_[b], bj_[b]) == j) return true;
    return false;
  };
  const double skin = skin_;
  auto scan = [&](std::uint32_t i, long cx, long cy, std::uint32_t from) {
    if (cx < 0 || cx >= g.nx || cy >= g.ny) return;
    const auto c = static_cast<std::size_t>(cy * g.nx + cx);
    const double xi = p_.x[i], yi = p_.y[i], ri = p_.radius[i] + skin;
    for (std::uint32_t j = std::max(from, g.start[c]); j < g.start[c + 1]; ++j) {
      const double dx = p_.x[j] - xi, dy = p_.y[j] - yi, cut = ri + p_.radius[j];
      if (!(dx * dx + dy * dy < cut * cut)) continue;
      if (!bonded(i, j)) { pi_.push_back(i); pj_.push_back(j); }
    }
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    const long cx = g.cell_x(p_.x[i]), cy = g.cell_y(p_.y[i]);
    scan(i, cx, cy, i + 1);          // own cell, later slots only
    scan(i, cx + 1, cy, 0);          // the four "forward" neighbour cells hold only later slots
    scan(i, cx - 1, cy + 1, 0);
    scan(i, cx, cy + 1, 0);
    scan(i, cx + 1, cy + 1, 0);
  }
  pkey_.resize(pi_.size());
  for (std::size_t q = 0; q < pi_.size(); ++q) pkey_[q] = pair_key(p_.id[pi_[q]], p_.id[pj_[q]]);
}

void World::build_wall_candidates() {
  wc_wall_.clear(); wc_p_.clear(); wc_key_.clear();
  for (std::uint32_t w = 0; w < walls_.size(); ++w)
    for (std::uint32_t k = 0; k < p_.size(); ++k) {
      const double cut = p_.radius[k] + walls_[w].radius + skin_;  // a wall's own radius (walls.hpp), 0 for a line
      if (segment_distance2(walls_[w], p_.x[k], p_.y[k]) < cut * cut) {
        wc_wall_.push_back(w); wc_p_.push_back(k); wc_key_.push_back(wall_key(w, p_.id[k]));
      }
    }
}

void World::partition_into_blocks() {
  // The block count depends on N only (never on threads): 8 bands for large worlds.
  const std::size_t n = p_.size();
  const std::size_t nblock = std::clamp<std::size_t>(n / 1024, 1, 8);
  const std::size_t size = (n + nblock - 1) / nblock;
  block_start_.assign(nblock + 1, 0);
  for (std::size_t b = 0; b <= nblock; ++b) block_start_[b] = std::min(n, b * size);
  auto block = [size](std::uint32_t k) { return k / size; };
  // Stable partition of pairs (already ordered by i): in-block pairs by block, then cross pairs.
  auto partition = [&](std::vector<std::uint32_t>& a, std::vector<std::uint32_t>& b, std::vector<std::size_t>& start,
                       std::size_t& cross, auto&& permute_rest) {
    const std::size_t m = a.size();
    std::vector<std::size_t> count(nblock + 1, 0);
    for (std::size_t q = 0; q < m; ++q) ++count[block(a[q]) == block(b[q]) ? block(a[q]) : nblock];
    start.assign(nblock + 1, 0);
    for (std::size_t blk = 0; blk < nblock; ++blk) start[blk + 1] = start[blk] + count[blk];
    cross = start[nblock];
    std::vector<std::size_t> fill(start.begin(), start.end());
    fill.push_back(cross);
    fill[nblock] = cross;
    std::vector<std::uint32_t> order(m);
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t g = block(a[q]) == block(b[q]) ? block(a[q]) : nblock;
      order[fill[g]++] = static_cast<std::uint32_t>(q);
    }
    std::vector<bool> done;  // permute_in_place: no copy of each array beside it (issue 17 item 4)
    auto apply = [&order, &done](auto& v) { permute_in_place(v, order, done); };
    apply(a); apply(b);
    permute_rest(apply);
  };
  partition(pi_, pj_, block_pair_start_, cross_pair_start_, [&](auto& apply) { apply(pkey_); });
  partition(bi_, bj_, block_bond_start_, cross_bond_start_, [&](auto& apply) {
    apply(bid_a_); apply(bid_b_); apply(bprops_); apply(bforces_); apply(bstate_);  // bshear_: set after
  });
}

void World::build_gather_lists() {
  // One list per particle: its cross-block pairs, then cross-block bonds, then wall candidates,
  // each in ascending order (the order in which the motion phase adds them).
  const std::size_t n = p_.size();
  const std::size_t nc = pi_.size() - cross_pair_start_, nbc = bi_.size() - cross_bond_start_;
  gstart_.assign(n + 1, 0);
  for (std::size_t q = cross_pair_start_; q < pi_.size(); ++q) { ++gstart_[pi_[q] + 1]; ++gstart_[pj_[q] + 1]; }
  for (std::size_t b = cross_bond_start_; b < bi_.size(); ++b) { ++gstart_[bi_[b] + 1]; ++gstart_[bj_[b] + 1]; }
  for (std::uint32_t k : wc_p_) ++gstart_[k + 1];
  for (std::size_t k = 0; k < n; ++k) gstart_[k + 1] += gstart_[k];
  gentry_.resize(gstart_[n]);
  std::vector<std::uint32_t> fill(gstart_.begin(), gstart_.end() - 1);
  auto code = [](std::size_t index, GatherKind kind) {
    return static_cast<std::uint32_t>(index << kGatherKindBits) | static_cast<std::uint32_t>(kind);
  };
  if (std::max({nc, nbc, wc_p_.size()}) >= (std::size_t{1} << (32 - kGatherKindBits)))
    throw SimulationError("the neighbour lists are too long for 32-bit gather entries");
  for (std::size_t c = 0; c < nc; ++c) {
    const std::size_t q = cross_pair_start_ + c;
    gentry_[fill[pi_[q]]++] = code(c, GatherKind::PairI);
    gentry_[fill[pj_[q]]++] = code(c, GatherKind::PairJ);
  }
  for (std::size_t c = 0; c < nbc; ++c) {
    const std::size_t b = cross_bond_start_ + c;
    gentry_[fill[bi_[b]]++] = code(c, GatherKind::BondI);
    gentry_[fill[bj_[b]]++] = code(c, GatherKind::BondJ);
  }
  for (std::size_t c = 0; c < wc_p_.size(); ++c) gentry_[fill[wc_p_[c]]++] = code(c, GatherKind::Wall);
  size_step_buffers();
}

void World::size_step_buffers() {
  // Sized here, at a rebuild, so that a step allocates nothing.
  const std::size_t nc = pi_.size() - cross_pair_start_, nbc = bi_.size() - cross_bond_start_;
  const std::size_t nwc = wc_p_.size();
  touch_list_.resize(pi_.size());
  pfx_.resize(nc); pfy_.resize(nc); pti_.resize(nc); ptj_.resize(nc);
  bfx_.resize(nbc); bfy_.resize(nbc); bti_.resize(nbc); btj_.resize(nbc);
  for (auto* v : {&wc_fx_, &wc_fy_, &wc_torque_, &wc_kn_, &wc_work_, &wc_slip_, &wc_dash_}) v->assign(nwc, 0.0);
  wc_touch_.assign(nwc, 0);
  const std::size_t units = (block_start_.size() - 1) + chunk_count(nc, kListChunk) + chunk_count(nbc, kListChunk) +
                            chunk_count(nwc, kListChunk);
  unit_slip_.assign(units, 0.0); unit_dash_.assign(units, 0.0); unit_broken_.assign(units, 0);
  const std::size_t nch = chunk_count(p_.size());
  for (auto* v : {&chunk_damp_, &chunk_grav_, &chunk_ext_, &chunk_v2_}) v->assign(nch, 0.0);
  chunk_bad_.assign(nch, 0);
  std::size_t threads = 1;
#ifdef _OPENMP
  threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
#endif
  if (pending_cracks_.size() < threads) pending_cracks_.resize(threads);
}

void World::compute_timestep() {
  // Every Verlet pair and every bonded pair counts as a contact (it may become one before the next
  // rebuild), so the bound holds until then: k_t = Σ(k_n + k_s), k_r = Σ k_s R² over contacts and walls, plus
  // Σ(k̄_nA + k̄_sA) and Σ(k̄_nI + k̄_sA R²) over bonds.
  const std::size_t n = p_.size();
  std::vector<double> kt(n, 0.0), kr(n, 0.0);
  const double inv_ratio = 1.0 / contact_.stiffness_ratio;
  // The rolling spring's k_r (rolling_resistance.hpp) acts on the rotation like k_s R² does.
  auto roll_k = [&](double kn, double ri, double rj) {
    return contact_.rolling_friction > 0.0 ? rolling_stiffness(kn, contact_.rolling_friction, ri * rj / (ri + rj)) : 0.0;
  };
  for (std::size_t q = 0; q < pi_.size(); ++q) {
    const auto i = pi_[q], j = pj_[q];
    const double ri = p_.radius[i], rj = p_.radius[j];
    const double kn = pair_normal_stiffness(contact_, ri, rj), ks = kn * inv_ratio;
    kt[i] += kn + ks; kt[j] += kn + ks;
    kr[i] += ks * ri * ri + roll_k(kn, ri, rj); kr[j] += ks * rj * rj + roll_k(kn, ri, rj);
  }
  for (std::size_t b = 0; b < bi_.size(); ++b) {
    const auto i = bi_[b], j = bj_[b];
    // the pair's contact (bonded pairs are not in the Verlet list), then the bond
    const double ri = p_.radius[i], rj = p_.radius[j];
    const double kn = pair_normal_stiffness(contact_, ri, rj), ks = kn * inv_ratio;
    kt[i] += kn + ks; kt[j] += kn + ks;
    kr[i] += ks * ri * ri + roll_k(kn, ri, rj); kr[j] += ks * rj * rj + roll_k(kn, ri, rj);
    const BondProperties& bp = bprops_[b];
    kt[i] += bp.kn_area + bp.ks_area; kt[j] += bp.kn_area + bp.ks_area;
    kr[i] += bp.kn_inertia + bp.ks_area * p_.radius[i] * p_.radius[i];
    kr[j] += bp.kn_inertia + bp.ks_area * p_.radius[j] * p_.radius[j];
  }
  for (std::size_t c = 0; c < wc_p_.size(); ++c) {
    const Wall& w = walls_[wc_wall_[c]];
    const auto k = wc_p_[c];
    // A wall with a radius (walls.hpp) meets the disk with pair_normal_stiffness <= kn + modulus, and
    // a rolling radius below R: this bound is kept for every wall (the step only a little smaller).
    const double kn = w.model.kn + w.model.modulus, ks = kn / w.model.stiffness_ratio;
    kt[k] += kn + ks;
    kr[k] += ks * p_.radius[k] * p_.radius[k] + rolling_stiffness(kn, w.model.rolling_friction, p_.radius[k]);
  }
  // A particle with no neighbour yet counts as having one contact of the particle model, so
  // that a free particle cannot make the timestep infinite.
  for (std::size_t k = 0; k < n; ++k) {
    if (kt[k] > 0) continue;
    const double kn = contact_.kn + contact_.modulus;
    kt[k] = kn * (1.0 + inv_ratio);
    kr[k] = kn * inv_ratio * p_.radius[k] * p_.radius[k];
  }
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    if (kt[k] > 0) dt = std::min(dt, std::sqrt(p_.mass[k] / kt[k]));
    if (kr[k] > 0) dt = std::min(dt, std::sqrt(1.0 / (p_.inv_inertia[k] * kr[k])));
  }
  dt_critical_ = dt;
  if (settings_.fixed_timestep > 0.0) {
    dt_ = settings_.fixed_timestep;
    if (dt_ > dt_critical_)
      throw SimulationError(fmt::format(
          "step {}, t = {:.6g} s: the timestep {:.6g} s is above the critical timestep {:.6g} s "
          "(min over particles of sqrt(m/k), contacts, walls and bonds included){}; lower the timestep "
          "or leave it automatic (safety x critical)",
          steps_, time_, dt_, dt_critical_, steps_ == 0 ? " and is refused" : " after contacts changed"));
  } else {
    if (!std::isfinite(dt))
      throw SimulationError(fmt::format("step {}: no contact, wall or bond sets a timestep; give a fixed timestep",
                                        steps_));
    dt_ = settings_.timestep_safety * dashpot_step_factor() * dt;
  }
}

bool World::rolls() const {
  if (contact_.rolling_friction > 0.0) return true;
  return std::any_of(walls_.begin(), walls_.end(), [](const Wall& w) { return w.model.rolling_friction > 0.0; });
}

double World::dashpot_step_factor() const {
  // Central differences with a dashpot on the half-step velocity are stable for
  // ω Δt < 2 (sqrt(1 + β²) − β), against 2 undamped (Belytschko, Liu & Moran 2000, "Nonlinear
  // Finite Elements", §6.3): the step shrinks by that factor for the largest dashpot fraction β
  // in the world. Measured: a bonded block with contact and bond dashpots β = 0.36 ran unstable at
  // safety 0.8 (its dashpots "dissipated" 97 J/m from 0.009 J/m of strain) and is stable at 0.8 × 0.70.
  double beta = std::max({contact_.normal_damping_ratio, contact_.shear_damping_ratio, settings_.bond_damping_ratio});
  for (const Wall& w : walls_) beta = std::max({beta, w.model.normal_damping_ratio, w.model.shear_damping_ratio});
  return beta > 0.0 ? std::sqrt(1.0 + beta * beta) - beta : 1.0;
}

}  // namespace drillsim::dem
