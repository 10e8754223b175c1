#pragma once
// Everything that makes a specimen (the packing before bonds): its recipe text is hashed to name
// the cached specimen, so a changed value never picks up a stale one.
#include <cstdint>
#include <string>

#include "cutter_dem/code_version.hpp"
#include "cutter_dem/engine/dem_numerics.hpp"
#include "cutter_dem/material/material.hpp"

namespace drillsim::dem {

struct GenesisRecipe {
  double width = 0.05, height = 0.1;    // box, m
  double radius_min = 1.4e-3;           // m
  double radius_ratio = 1.66;
  std::string radius_distribution = "uniform";
  double porosity = 0.16;               // target of the growth stage (2D)
  double isotropic_stress = 1e6;        // Pa, installed in step 2 (about 1% of the expected UCS)
  double isotropic_tolerance = 0.2;     // relative
  double bulk_density = 2620.0;         // kg/m³
  double contact_modulus = 83e9;        // Pa
  double stiffness_ratio = 3.8;
  DemNumerics numerics;                 // local damping α 0.7, Δt safety 0.8 (quasi-static packing)
  int min_contacts = 3;                 // fewer: a floater, grown in its cage until it has them
  std::uint64_t seed = 1;
  // The code that makes the packing (code_version.hpp): part of the cache key, so a specimen made
  // by other genesis or engine code is never reused. Derived from the sources at build time.
  std::string code_version{specimen_code_version()};

  /// Stiffness of the grains during genesis (GenesisRecipe::of): the design's Carthage values.
  static constexpr double reference_contact_modulus = 83e9, reference_stiffness_ratio = 3.8;
  /// The genesis recipe of a specimen of `material`'s grains in a width × height box, σ₀ installed
  /// at the reference stiffness (see genesis_recipe.cpp).
  static GenesisRecipe of(const Material& m, double width, double height, double isotropic_stress);
  void validate() const;
  /// Canonical text of every field (hashed for the cache).
  std::string text() const;
};

}  // namespace drillsim::dem
