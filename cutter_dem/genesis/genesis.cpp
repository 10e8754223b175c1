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
#include "cutter_dem/genesis/cage_fit.hpp"
#include "cutter_dem/genesis/packing_measures.hpp"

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

/// The genesis world: grains of size scale·radii[k] in a box of frictionless walls.
struct GenesisBox {
  World w;
  std::vector<double> size;  // per grain id: its radius at scale 1 (floaters grow theirs)
  double scale = 1.0, rho_p = 0.0;
  void apply_radii() {
    Particles& P = w.particles();
    for (std::size_t k = 0; k < P.size(); ++k) P.set_radius(k, scale * size[P.id[k]], rho_p);
    w.request_rebuild();
  }
};

/// Scales every radius until the mean wall stress is within `tolerance` (relative) of the target:
/// secant steps on σ against the radius strain ε (the jammed packing is far softer than E_c, and
/// its stiffness changes as contacts form), the first step from Δσ ≈ E_c ε. Returns the stress.
double install_isotropic_stress(GenesisBox& g, const GenesisRecipe& r, int max_iterations, double tolerance) {
  double sigma = wall_stress(g.w, r.width, r.height);
  double prev_sigma = 0.0, prev_scale = 0.0;
  for (int it = 0; it < max_iterations && std::fabs(sigma - r.isotropic_stress) > tolerance * r.isotropic_stress; ++it) {
    double stiffness = r.contact_modulus / 0.7;
    if (it > 0 && prev_scale != g.scale) {
      const double secant = (sigma - prev_sigma) / (g.scale / prev_scale - 1.0);
      if (secant > 0) stiffness = std::clamp(secant, 1e-3 * r.contact_modulus, 2.0 * r.contact_modulus);
    }
    double eps = std::clamp((r.isotropic_stress - sigma) / stiffness, -0.02, 0.02);
    // Far below the target the packing is not yet jammed: grow by 0.2% steps until it is.
    if (sigma < 0.1 * r.isotropic_stress) eps = std::max(eps, 2e-3);
    prev_sigma = sigma;
    prev_scale = g.scale;
    g.scale *= 1.0 + eps;
    g.apply_radii();
    settle(g.w, 5000, 300);
    sigma = wall_stress(g.w, r.width, r.height);
    if (std::getenv("DRILLSIM_DEBUG_GENESIS"))
      inform(fmt::format("genesis stress it {} scale {:.6f} sigma {:.4g}", it, g.scale, sigma), true);
  }
  return sigma;
}

double box_porosity(const World& w, double width, double height) {
  double area = 0.0;
  for (double rad : w.particles().radius) area += std::numbers::pi * rad * rad;
  return 1.0 - area / (width * height);
}

}  // namespace

Specimen make_specimen(const GenesisRecipe& r) {
  r.validate();
  const bool debug = std::getenv("DRILLSIM_DEBUG_GENESIS") != nullptr;
  Random rng(Random::derive(r.seed, 0x9e5e515));
  const std::vector<double> radii = draw_radii(r, rng);
  const double s0 = 0.5;
  const auto pos = place(r, radii, s0, rng);

  WorldSettings ws;
  r.numerics.apply(ws);
  GenesisBox g{World(ws), radii, s0, r.bulk_density / (1.0 - r.porosity)};
  World& w = g.w;
  ContactModel frictionless;
  frictionless.modulus = r.contact_modulus;
  frictionless.stiffness_ratio = r.stiffness_ratio;
  frictionless.friction = 0.0;  // frictionless grains and walls pack densely and isotropically
  r.numerics.apply(frictionless);
  w.set_contact_model(frictionless);
  for (std::size_t k = 0; k < radii.size(); ++k) w.add_particle(pos[k].first, pos[k].second, s0 * radii[k], g.rho_p);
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
  // 1. grow to full size in stages, rearranging between them
  const int stages = 10;
  for (int st = 1; st <= stages; ++st) {
    g.scale = s0 + (1.0 - s0) * st / stages;
    g.apply_radii();
    settle(w, 3000, 300);
    progress.update(0.5 * st / stages, "growing");
  }
  settle(w, 20000);
  if (debug) inform(fmt::format("genesis grown: porosity {:.4f} sigma {:.4g}", box_porosity(w, r.width, r.height),
                                wall_stress(w, r.width, r.height)), true);
  // 2. isotropic stress by a uniform radius change
  // within a quarter of the recipe's tolerance: the floaters grown next add a little stress
  const double sigma = install_isotropic_stress(g, r, 200, 0.25 * r.isotropic_tolerance);
  progress.update(0.7, fmt::format("isotropic stress {:.3g} MPa", sigma / 1e6));
  if (debug) inform(fmt::format("genesis stressed: porosity {:.4f} scale {:.5f}", box_porosity(w, r.width, r.height), g.scale), true);
  // 3. floaters (fewer than min_contacts contacts, grains and box walls): each is grown, and moved
  // within its cage, until it is held by three (cage_fit.hpp), in id order, with the rest of the
  // packing still. Grains are removed only if their cage is too big for the largest grain.
  const double cap = g.scale * r.radius_min * r.radius_ratio;
  std::vector<std::uint8_t> was_floater(radii.size(), 0);
  long removed = 0;
  // rounds: a grain removed (its cage too big) may leave a neighbour short, fitted in the next
  for (int round = 0; round < 4; ++round) {
    w.prepare();
    const std::vector<int> degree = contacts_per_grain(w, r.width, r.height);
    Particles& P = w.particles();
    std::vector<std::pair<ParticleId, std::size_t>> floaters;
    for (std::size_t k = 0; k < P.size(); ++k)
      if (degree[k] < r.min_contacts) floaters.emplace_back(P.id[k], k);
    if (floaters.empty()) break;
    std::sort(floaters.begin(), floaters.end());  // id order: independent of storage order
    // cells of 2 R_max: a grain that a floater grown to R_max can reach is within its 5×5 cells
    const double h = 2.0 * cap;
    const long nx = std::max(1L, static_cast<long>(r.width / h)), ny = std::max(1L, static_cast<long>(r.height / h));
    auto cell_of = [&](double x, double y) {
      return std::pair<long, long>{std::clamp(static_cast<long>(x / r.width * nx), 0L, nx - 1),
                                   std::clamp(static_cast<long>(y / r.height * ny), 0L, ny - 1)};
    };
    std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(nx * ny));
    for (std::size_t k = 0; k < P.size(); ++k) {
      const auto [cx, cy] = cell_of(P.x[k], P.y[k]);
      cells[static_cast<std::size_t>(cy * nx + cx)].push_back(k);
    }
    // the overlap of a contact under the isotropic stress: F = σ·2R·t over k_n = E_c·t
    const double overlap = std::clamp(2.0 * r.isotropic_stress / r.contact_modulus, 1e-7, 1e-3);
    for (const auto& [id, k] : floaters) {
      Cage cage;
      cage.width = r.width;
      cage.height = r.height;
      const auto [cx, cy] = cell_of(P.x[k], P.y[k]);
      for (long i = std::max(0L, cx - 2); i <= std::min(nx - 1, cx + 2); ++i)
        for (long j = std::max(0L, cy - 2); j <= std::min(ny - 1, cy + 2); ++j)
          for (std::size_t o : cells[static_cast<std::size_t>(j * nx + i)]) {
            if (o == k) continue;
            cage.x.push_back(P.x[o]);
            cage.y.push_back(P.y[o]);
            cage.radius.push_back(P.radius[o]);
          }
      const CageFit f = fit_in_cage(cage, P.x[k], P.y[k], P.radius[k], std::max(cap, P.radius[k]), overlap);
      if (debug)
        inform(fmt::format("genesis floater {} ({} contacts): radius {:.4g} -> {:.4g} mm, moved {:.3g} mm, {} contacts{}",
                           id, degree[k], P.radius[k] * 1e3, f.radius * 1e3, std::hypot(f.x - P.x[k], f.y - P.y[k]) * 1e3,
                           f.contacts, f.fits_at_cap ? " (loose at the cap)" : ""), true);
      if (f.fits_at_cap || f.contacts < r.min_contacts) {  // its cage is too big for the largest grain
        w.remove_particle(id);
        ++removed;
        continue;
      }
      was_floater[id] = 1;
      P.x[k] = f.x;  // stays in its cell's neighbourhood (within its cage)
      P.y[k] = f.y;
      P.set_radius(k, f.radius, g.rho_p);
      g.size[id] = f.radius / g.scale;
    }
    w.request_rebuild();
  }
  // 4. what is left short of contacts after the last round is removed (counted), peeling the
  // contact graph (its k-core) without letting the packing move.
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
    std::vector<int> degree = contacts_per_grain(w, r.width, r.height);
    std::vector<std::uint8_t> gone(P.size(), 0);
    std::vector<std::uint32_t> queue;
    for (std::size_t k = 0; k < P.size(); ++k)
      if (degree[k] < r.min_contacts) { gone[k] = 1; queue.push_back(static_cast<std::uint32_t>(k)); }
    while (!queue.empty()) {
      const std::uint32_t k = queue.back();
      queue.pop_back();
      for (std::uint32_t o : nb[k])
        if (!gone[o] && --degree[o] < r.min_contacts) { gone[o] = 1; queue.push_back(o); }
    }
    for (std::size_t k = 0; k < P.size(); ++k)
      if (gone[k]) { w.remove_particle(P.id[k]); ++removed; }
  }
  w.prepare();
  // 5. touching pairs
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
  sp.particle_density = g.rho_p;
  sp.width = r.width;
  sp.height = r.height;
  sp.porosity = box_porosity(w, r.width, r.height);
  // interior: away from the walls by one largest grain diameter (PFC's measurement region)
  const double m = 2.0 * cap;
  sp.interior_porosity = sampled_porosity(sp.x, sp.y, sp.radius, m, m, r.width - m, r.height - m, 0.05 * r.radius_min);
  sp.isotropic_stress = box_wall_stress(P, r.width, r.height, r.contact_modulus);
  sp.floaters_removed = removed;
  sp.floaters_grown = std::count(was_floater.begin(), was_floater.end(), 1);
  sp.recipe_text = r.text();
  sp.recipe_hash = recipe_hash(sp.recipe_text);
  progress.finish(fmt::format("{} grains, porosity {:.3f} (interior {:.3f}), {:.2f} MPa, mean contacts {:.2f}, "
                              "{} floaters grown, {} removed",
                              sp.size(), sp.porosity, sp.interior_porosity, sp.isotropic_stress / 1e6,
                              sp.mean_contacts(), sp.floaters_grown, removed));
  return sp;
}

Specimen cached_specimen(const GenesisRecipe& recipe, bool* reused, std::filesystem::path* file) {
  const std::string hash = recipe_hash(recipe.text());
  const std::filesystem::path path = cache_dir("specimens") / (hash + ".h5");
  if (file) *file = path;
  if (std::filesystem::exists(path)) {
    try {
      Specimen s = Specimen::load(path);
      if (s.recipe_text == recipe.text()) {
        if (reused) *reused = true;
        return s;
      }
    } catch (const std::exception&) {
      // unreadable or of an older layout: made again below (and overwritten)
    }
  }
  Specimen s = make_specimen(recipe);
  s.save(path);
  if (reused) *reused = false;
  return s;
}

}  // namespace drillsim::dem
