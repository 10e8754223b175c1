#include "cutter_dem/genesis/bond_specimen.hpp"

#include <cmath>

#include "core/random.hpp"
#include "cutter_dem/engine/bond_law.hpp"

namespace drillsim::dem {

ContactModel contact_model_of(const Material& m) {
  ContactModel c;
  c.modulus = m.contact_modulus;
  c.stiffness_ratio = m.contact_stiffness_ratio;
  c.friction = m.friction;
  c.rolling_friction = m.rolling_friction;
  return c;
}

World make_bonded_world(const Specimen& s, const Material& m, const WorldSettings& settings) {
  World w(settings);
  w.set_contact_model(contact_model_of(m));
  BondInterfaceModel faces;
  faces.enabled = m.broken_interface;
  faces.friction = m.interface_friction;
  faces.opening_limit = m.interface_opening_limit;
  w.set_bond_interface(faces);
  for (std::size_t k = 0; k < s.size(); ++k) w.add_particle(s.x[k], s.y[k], s.radius[k], s.particle_density);
  Random rng(Random::derive(m.seed, 0xb0d5));
  auto positive_normal = [&rng](double mean, double sd) {
    for (;;) {
      const double v = rng.normal(mean, sd);
      if (v > 0.0) return v;
    }
  };
  const double tan_phi = std::tan(m.bond_friction_angle);
  // Slits draw from a stream of their own, so the strengths of a material without them are as before.
  Random slits(Random::derive(m.seed, 0x5117));
  w.reserve_bonds(s.touch_a.size());
  for (std::size_t b = 0; b < s.touch_a.size(); ++b) {
    const auto i = s.touch_a[b], j = s.touch_b[b];
    const double sigma = positive_normal(m.tensile_strength_mean, m.tensile_strength_sd);
    const double tau = positive_normal(m.shear_strength_mean, m.shear_strength_sd);
    const BondProperties p = make_bond_properties(s.radius[i], s.radius[j], m.bond_modulus, m.bond_stiffness_ratio,
                                                  m.bond_radius_multiplier, sigma, tau, tan_phi);
    if (m.slit_fraction > 0.0 && slits.uniform() < m.slit_fraction) w.add_interface(i, j, p);
    else w.add_bond(i, j, p);
  }
  return w;
}

}  // namespace drillsim::dem
