#include "cutter_dem/genesis/genesis_recipe.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim::dem {

GenesisRecipe GenesisRecipe::of(const Material& m, double width, double height, double isotropic_stress) {
  GenesisRecipe r;
  r.width = width;
  r.height = height;
  r.radius_min = m.radius_min;
  r.radius_ratio = m.radius_ratio;
  r.radius_distribution = m.radius_distribution;
  r.bulk_density = m.bulk_density;
  // Genesis grains are frictionless, so the packing is a geometric thing: it is made with a
  // reference stiffness whatever the material's, and σ₀ is installed at that stiffness. So a
  // packing depends only on the grains, the box, σ₀ and the seed: materials that differ in their
  // moduli (calibration steps, the calibrated material) share it, and a calibration found on a
  // packing holds for every test of that size and seed. Bonded with a material of modulus E_c,
  // the locked-in stress is σ₀·E_c/E_ref (0.76 MPa for the calibrated Carthage limestone: still
  // "about 1% of the UCS").
  r.contact_modulus = reference_contact_modulus;
  r.stiffness_ratio = reference_stiffness_ratio;
  r.isotropic_stress = isotropic_stress;
  r.seed = m.seed;
  return r;
}

void GenesisRecipe::validate() const {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("specimen genesis: " + what);
  };
  need(width > 0 && height > 0, "width and height must be > 0");
  need(radius_min > 0 && radius_ratio >= 1, "radius_min > 0 and radius_ratio >= 1 required");
  need(width > 4 * radius_min * radius_ratio && height > 4 * radius_min * radius_ratio,
       fmt::format("the box ({:g} x {:g} m) must be at least 4 of the largest grains ({:g} m) across", width, height,
                   2 * radius_min * radius_ratio));
  need(porosity > 0.05 && porosity < 0.5, "porosity must be in (0.05, 0.5)");
  need(isotropic_stress >= 0, "isotropic_stress must be >= 0");
  if (const std::string why = numerics.check(); !why.empty()) need(false, why);
  need(min_contacts >= 0 && min_contacts <= 6, "min_contacts must be in [0, 6]");
  const double n = width * height / (3.14159 * radius_min * radius_min);
  need(n < 2e6, fmt::format("about {:.0f} particles: too many (R_min too small for the box)", n));
}

std::string GenesisRecipe::text() const {
  return fmt::format(
      // The code version (derived from the sources) names the algorithm: no tag to bump by hand.
      "genesis code {}\nwidth {:.17g}\nheight {:.17g}\nradius_min {:.17g}\nradius_ratio {:.17g}\ndistribution {}\n"
      "porosity {:.17g}\nisotropic_stress {:.17g}\nisotropic_tolerance {:.17g}\nbulk_density {:.17g}\n"
      "contact_modulus {:.17g}\nstiffness_ratio {:.17g}\nlocal_damping {:.17g}\ntimestep_safety {:.17g}\n"
      "min_contacts {}\nseed {}\n{}",
      code_version, width, height, radius_min, radius_ratio, radius_distribution, porosity, isotropic_stress, isotropic_tolerance,
      bulk_density, contact_modulus, stiffness_ratio, numerics.local_damping, numerics.timestep_safety, min_contacts, seed,
      // the kind and skin only when not the default (the text of every cached specimen stays)
      numerics.recipe_suffix().empty() ? "" : "numerics" + numerics.recipe_suffix() + "\n");
}

}  // namespace drillsim::dem
