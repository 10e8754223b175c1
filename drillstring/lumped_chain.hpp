#pragma once
// The drillstring turned into a lumped axial + torsional chain of nodes 0 (surface) .. n (bit).
//
// Each element of length L_e takes the properties of its section: axial stiffness k = EA/L_e,
// torsional stiffness k_t = G J_p / L_e, Kelvin–Voigt dampers c = τ k, and gives half of its mass
// ρ A L_e and of its polar inertia ρ J_p L_e to each end node (lumped mass). Each node carries
// its buoyed weight m_j g (1 - ρ_mud/ρ_steel) and mud dampers proportional to the string length
// it stands for. The VARD section is one element whose axial stiffness is the tool's spring.
// The bit section is rigid: its mass and inertia go to the bottom node (no element).
#include <vector>

#include "drillstring/string_definition.hpp"

namespace drillsim::drillstring {

struct LumpedChain {
  // nodes j = 0..n
  std::vector<double> mass;             // kg
  std::vector<double> inertia;          // kg m^2 (about the string axis)
  std::vector<double> buoyed_weight;    // N, downwards
  std::vector<double> mud_axial;        // N s/m
  std::vector<double> mud_torsional;    // N m s/rad
  std::vector<double> depth;            // m, node position along the string from the surface
  // elements e = 0..n-1 between nodes e and e+1
  std::vector<double> k_axial;          // N/m
  std::vector<double> c_axial;          // N s/m
  std::vector<double> k_torsional;      // N m/rad
  std::vector<double> c_torsional;      // N m s/rad
  std::vector<int> element_section;     // index of the section the element belongs to
  int vard_element = -1;                // element carrying the VARD force pair, -1 for none

  int nodes() const { return static_cast<int>(mass.size()); }
  int elements() const { return static_cast<int>(k_axial.size()); }
  double total_buoyed_weight() const;
  double total_mass() const;
};

/// Builds the chain; `element_factor` multiplies every section's element count (fidelity knob),
/// rounded, at least 1 (the VARD section always stays one element).
LumpedChain build_chain(const StringDefinition& def, double element_factor = 1.0);

/// Natural frequencies (Hz, ascending) of the chain's axial or torsional motion, with the top node
/// held by a spring of `top_stiffness` (infinite: fixed; 0: free) and the bit node by
/// `bottom_stiffness` (0: free). Dense generalised eigenproblem: for checks and small chains.
enum class Motion { Axial, Torsional };
std::vector<double> natural_frequencies(const LumpedChain& chain, Motion motion, double top_stiffness,
                                        double bottom_stiffness, int how_many);

}  // namespace drillsim::drillstring
