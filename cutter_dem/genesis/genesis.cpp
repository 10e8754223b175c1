#include "cutter_dem/genesis/genesis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include <fmt/format.h>

#include "core/cache_dir.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/progress.hpp"
#include "core/random.hpp"
#include "cutter_dem/engine/world.hpp"

namespace drillsim::dem {

namespace {

std::vector<double> draw_radii(const GenesisRecipe& r, Random& rng) {
  // Radii until the disks' area is (1 − n) of the box: the porosity is met exactly at full size.
  const double r_max = r.radius_min * r.radius_ratio, target = (1.0 - r.porosity) * r.width * r.height;
  std::vector<double> radii;
  double area = 0.0;
  while (area < target) {
    double rad;
    if (r.radius_distribution == "uniform") {
      rad = rng.uniform(r.radius_min, r_max);
    } else {  // normal about the middle, 1/4 of the range as sd, clipped
      do rad = rng.normal(0.5 * (r.radius_min + r_max), 0.25 * (r_max - r.radius_min));
      while (rad < r.radius_min || rad > r_max);
    }
    radii.push_back(rad);
    area += std::numbers::pi * rad * rad;
  }
  return radii;
}

/// Random sequential placement of disks of radius s·r without overlap (grid-accelerated).
std::vector<std::pair<double, double>> place(const GenesisRecipe& r, const std::vector<double>& radii, double s,
                                             Random& rng) {
  const double r_max = s * r.radius_min * r.radius_ratio, h = 2.0 * r_max;
  const long nx = std::max(1L, static_cast<long>(r.width / h)), ny = std::max(1L, static_cast<long>(r.height / h));
  std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(nx * ny));
  std::vector<std::pair<double, double>> pos(radii.size());
  auto cell = [&](double x, double y) {
    return std::pair<long, long>{std::clamp(static_cast<long>(x / r.width * nx), 0L, nx - 1),
                                 std::clamp(static_cast<long>(y / r.height * ny), 0L, ny - 1)};
  };
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double rk = s * radii[k];
    double x = 0, y = 0;
    for (int attempt = 0; attempt < 1000; ++attempt) {
      x = rng.uniform(rk, r.width - rk);
      y = rng.uniform(rk, r.height - rk);
      const auto [cx, cy] = cell(x, y);
      bool free = true;
      for (long i = std::max(0L, cx - 1); i <= std::min(nx - 1, cx + 1) && free; ++i)
        for (long j = std::max(0L, cy - 1); j <= std::min(ny - 1, cy + 1) && free; ++j)
          for (std::size_t o : cells[static_cast<std::size_t>(j * nx + i)]) {
            const double dx = pos[o].first - x, dy = pos[o].second - y, c = rk + s * radii[o];
            if (dx * dx + dy * dy < c * c) { free = false; break; }
          }
      if (free) break;
    }
    pos[k] = {x, y};
    const auto [cx, cy] = cell(x, y);
    cells[static_cast<std::size_t>(cy * nx + cx)].push_back(k);
  }
  return pos;
}

/// Mean compressive stress on the four walls, Pa (force per unit length, t = 1 m).
double wall_stress(World& w, double width, double height) {
  const auto& W = w.walls();
  return 0.25 * (std::fabs(W[0].force_y) / width + std::fabs(W[1].force_x) / height +
                 std::fabs(W[2].force_y) / width + std::fabs(W[3].force_x) / height);
}

/// Runs until the mean speed is small compared with the grain size per unit time, or max steps.
void settle(World& w, long max_steps, long min_steps = 200) {
  long done = 0;
  while (done < max_steps) {
    w.run(100);
    done += 100;
    if (done < min_steps) continue;
    const double ke = w.energy().kinetic;
    double m = 0.0;
    for (double mk : w.particles().mass) m += mk;
    const double v_rms = std::sqrt(2.0 * ke / m);
    // quiet when grains move less than 1e-6 of their radius per timestep
    if (v_rms * w.timestep() < 1e-6 * w.particles().radius[0]) break;
  }
}

}  // namespace

Specimen make_specimen(const GenesisRecipe& r) {
  r.validate();
  Random rng(Random::derive(r.seed, 0x9e5e515));
  const std::vector<double> radii = draw_radii(r, rng);
  const double rho_p = r.bulk_density / (1.0 - r.porosity);
  const double s0 = 0.5;
  const auto pos = place(r, radii, s0, rng);

  WorldSettings ws;
  ws.local_damping = r.local_damping;
  ws.timestep_safety = r.timestep_safety;
  World w(ws);
  ContactModel frictionless;
  frictionless.modulus = r.contact_modulus;
  frictionless.stiffness_ratio = r.stiffness_ratio;
  frictionless.friction = 0.0;  // frictionless grains and walls pack densely and isotropically
  w.set_contact_model(frictionless);
  for (std::size_t k = 0; k < radii.size(); ++k) w.add_particle(pos[k].first, pos[k].second, s0 * radii[k], rho_p);
  Wall wall;
  wall.model = frictionless;
  auto add = [&](double ax, double ay, double bx, double by) {
    wall.ax = ax; wall.ay = ay; wall.bx = bx; wall.by = by;
    w.add_wall(wall);
  };
  add(0, 0, r.width, 0);                // bottom
  add(r.width, 0, r.width, r.height);   // right
  add(r.width, r.height, 0, r.height);  // top
  add(0, r.height, 0, 0);               // left

  Progress progress(fmt::format("genesis ({} grains)", radii.size()), 1.0, "");
  auto set_scale = [&](double s) {
    Particles& P = w.particles();
    for (std::size_t k = 0; k < P.size(); ++k) P.set_radius(k, s * radii[P.id[k]], rho_p);
    w.request_rebuild();
  };
  // 1. grow to full size in stages, rearranging between them
  const int stages = 10;
  for (int st = 1; st <= stages; ++st) {
    set_scale(s0 + (1.0 - s0) * st / stages);
    settle(w, 3000, 300);
    progress.update(0.6 * st / stages, "growing");
  }
  settle(w, 20000);
  // 2. isotropic stress: scale radii on the wall stress (Δσ ≈ E_c ε for a uniform radius strain ε)
  double scale = 1.0, sigma = wall_stress(w, r.width, r.height);
  for (int it = 0; it < 200 && std::fabs(sigma - r.isotropic_stress) > r.isotropic_tolerance * r.isotropic_stress; ++it) {
    // Far below the target the packing is not yet jammed: grow by 0.2% steps until it is.
    double eps = std::clamp(0.7 * (r.isotropic_stress - sigma) / r.contact_modulus, -0.02, 0.02);
    if (sigma < 0.1 * r.isotropic_stress) eps = std::max(eps, 2e-3);
    scale *= 1.0 + eps;
    set_scale(scale);
    settle(w, 5000, 300);
    sigma = wall_stress(w, r.width, r.height);
    if (std::getenv("DRILLSIM_DEBUG_GENESIS"))
      inform(fmt::format("genesis it {} scale {:.5f} sigma {:.4g} contacts {}", it, scale, sigma, w.contact_count()), true);
    progress.update(0.6 + 0.3 * std::min(1.0, it / 20.0), fmt::format("isotropic stress {:.3g} MPa", sigma / 1e6));
  }
  // 3. floaters: fewer than min_contacts contacts (grains and box walls). Removing one can leave
  // a neighbour short, so the contact graph is peeled until every grain has enough (its k-core),
  // without letting the packing move in between (a relaxation would let the locked-in stress,
  // and contacts, go).
  long floaters = 0;
  {
    w.prepare();
    const Particles& P = w.particles();
    std::vector<std::vector<std::uint32_t>> nb(P.size());
    for (const PairKey key : w.verlet_pair_keys()) {
      const auto i = w.index_of(static_cast<ParticleId>(key >> 32));
      const auto j = w.index_of(static_cast<ParticleId>(key & 0xffffffffu));
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], rs = P.radius[i] + P.radius[j];
      if (dx * dx + dy * dy < rs * rs) {
        nb[i].push_back(static_cast<std::uint32_t>(j));
        nb[j].push_back(static_cast<std::uint32_t>(i));
      }
    }
    std::vector<int> degree(P.size());
    std::vector<std::uint8_t> gone(P.size(), 0);
    std::vector<std::uint32_t> queue;
    for (std::size_t k = 0; k < P.size(); ++k) {
      // contacts with the box walls count (PFC counts them too); the box is at x, y in [0, W]x[0, H]
      const int walls = (P.x[k] - P.radius[k] < 0.0) + (P.x[k] + P.radius[k] > r.width) +
                        (P.y[k] - P.radius[k] < 0.0) + (P.y[k] + P.radius[k] > r.height);
      degree[k] = static_cast<int>(nb[k].size()) + walls;
      if (degree[k] < r.min_contacts) { gone[k] = 1; queue.push_back(static_cast<std::uint32_t>(k)); }
    }
    if (std::getenv("DRILLSIM_DEBUG_GENESIS")) {
      int hist[8] = {0};
      for (int d : degree) ++hist[std::min(d, 7)];
      inform(fmt::format("degree histogram {} {} {} {} {} {} {} {}", hist[0], hist[1], hist[2], hist[3], hist[4], hist[5],
                         hist[6], hist[7]), true);
    }
    while (!queue.empty()) {
      const std::uint32_t k = queue.back();
      queue.pop_back();
      for (std::uint32_t o : nb[k])
        if (!gone[o] && --degree[o] < r.min_contacts) { gone[o] = 1; queue.push_back(o); }
    }
    for (std::size_t k = 0; k < P.size(); ++k)
      if (gone[k]) { w.remove_particle(P.id[k]); ++floaters; }
  }
  w.prepare();
  // 4. touching pairs
  Specimen sp;
  const Particles& P = w.particles();
  std::vector<std::int64_t> slot_of_id(radii.size(), -1);
  for (std::size_t k = 0; k < P.size(); ++k) {
    slot_of_id[P.id[k]] = static_cast<std::int64_t>(sp.x.size());
    sp.x.push_back(P.x[k]);
    sp.y.push_back(P.y[k]);
    sp.radius.push_back(P.radius[k]);
  }
  for (const PairKey key : w.verlet_pair_keys()) {
    const auto a = static_cast<ParticleId>(key >> 32), b = static_cast<ParticleId>(key & 0xffffffffu);
    const auto i = w.index_of(a), j = w.index_of(b);
    const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], rs = P.radius[i] + P.radius[j];
    if (dx * dx + dy * dy < rs * rs) {
      sp.touch_a.push_back(static_cast<std::uint32_t>(slot_of_id[a]));
      sp.touch_b.push_back(static_cast<std::uint32_t>(slot_of_id[b]));
    }
  }
  double area = 0.0;
  for (double rad : sp.radius) area += std::numbers::pi * rad * rad;
  sp.particle_density = rho_p;
  sp.width = r.width;
  sp.height = r.height;
  sp.porosity = 1.0 - area / (r.width * r.height);
  sp.isotropic_stress = wall_stress(w, r.width, r.height);
  sp.floaters_removed = floaters;
  sp.recipe_text = r.text();
  sp.recipe_hash = recipe_hash(sp.recipe_text);
  progress.finish(fmt::format("{} grains, porosity {:.3f}, {:.2f} MPa, {} floaters removed", sp.size(), sp.porosity,
                              sp.isotropic_stress / 1e6, floaters));
  return sp;
}

Specimen cached_specimen(const GenesisRecipe& recipe, bool* reused, std::filesystem::path* file) {
  const std::string hash = recipe_hash(recipe.text());
  const std::filesystem::path path = cache_dir("specimens") / (hash + ".h5");
  if (file) *file = path;
  if (std::filesystem::exists(path)) {
    Specimen s = Specimen::load(path);
    if (s.recipe_text == recipe.text()) {
      if (reused) *reused = true;
      return s;
    }
  }
  Specimen s = make_specimen(recipe);
  s.save(path);
  if (reused) *reused = false;
  return s;
}

}  // namespace drillsim::dem
