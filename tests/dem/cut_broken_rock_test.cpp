// A cut at pressure works against the broken rock's strength, not the intact rock's peak (docs/cutting.md,
// "The resolved cut works against the broken rock's strength"; decision 124). Two rocks with the same UCS,
// E and ν — broken bonds leaving bare disk contacts (Potyondy & Cundall 2004, the shipped material) or
// keeping their faces (Potyondy 2012's flat-joint element, bond_interface.hpp), whose confined residual is
// 1.6–2.6× higher (residual_strength_test.cpp) — cut the same scratch at 20 MPa: the second needs the
// larger force. Measured on the default table's recipe at d = 8 R_min (30 MPa): ε 1.4× (two packings);
// here (2026-12-18): ε 80.6 / 90.0 / 77.1 MPa bare against 168.2 / 107.5 / 121.8 with faces (means 1.60×),
// UCS 110 / 118 / 125 against 122 / 122 / 126 MPa (1.05×). One packing alone can be as low as 1.19×,
// so the mean of three is asserted.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "cut_test_util.hpp"
#include "cutter_dem/genesis/genesis.hpp"
#include "cutter_dem/ucs/ucs_run.hpp"
#include "ucs_test_util.hpp"

namespace drillsim::dem::cutting {
namespace {

// The small test scratch at 20 MPa (test_cuts::pressed_scratch), on either rock.
CutSetup pressed_scratch(std::uint64_t seed, bool faces) {
  CutSetup s = test_cuts::pressed_scratch(seed);
  s.material.broken_interface = faces;
  return s;
}

double ucs_of(Material m) {
  const UcsSettings s = test_ucs::small_settings(0.0);
  const Specimen sp = make_specimen(GenesisRecipe::of(m, s.width, s.height, s.isotropic_stress));
  return run_ucs_test(sp, m, s).figures.ucs;
}

}  // namespace

TEST(CutAtPressure, NeedsMoreForceOnARockWhoseBrokenStateIsStrongerAtTheSameUcs) {
  double eps_bare = 0, eps_faces = 0, ucs_bare = 0, ucs_faces = 0;
  const std::vector<std::uint64_t> seeds = {1, 2, 3};
  for (std::uint64_t seed : seeds) {
    const CutSetup bare = pressed_scratch(seed, false), faces = pressed_scratch(seed, true);
    const double b = run_cut(bare).figures.specific_energy_Pa, f = run_cut(faces).figures.specific_energy_Pa;
    const double ub = ucs_of(bare.material), uf = ucs_of(faces.material);
    std::printf("seed %llu: eps bare %.4g / faces %.4g MPa; UCS %.4g / %.4g MPa\n",
                static_cast<unsigned long long>(seed), b / 1e6, f / 1e6, ub / 1e6, uf / 1e6);
    eps_bare += b / 3;
    eps_faces += f / 3;
    ucs_bare += ub / 3;
    ucs_faces += uf / 3;
  }
  // the same intact rock (UCS within 10 %) ...
  EXPECT_NEAR(ucs_faces / ucs_bare, 1.0, 0.1);
  // ... and a cut that is harder on the stronger broken rock
  EXPECT_GT(eps_faces / eps_bare, 1.2);
}

}  // namespace drillsim::dem::cutting
