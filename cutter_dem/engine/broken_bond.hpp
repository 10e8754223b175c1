#pragma once
// The record of a broken bond (a crack in the bonded-particle model).
#include "cutter_dem/engine/bond_law.hpp"
#include "cutter_dem/engine/pair_key.hpp"

namespace drillsim::dem {

struct BrokenBond {
  double time = 0.0;        // s
  double x = 0.0, y = 0.0;  // midpoint of the bond (between the two disk surfaces), m
  BondFailure mode = BondFailure::Tensile;
  ParticleId a = 0, b = 0;  // the two particles
  double energy = 0.0;      // strain energy the bond held when it broke, J/m
};

}  // namespace drillsim::dem
